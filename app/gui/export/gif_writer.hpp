// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Animated GIFs written in-process, one frame at a time: each frame's 256-colour palette comes
/// from libimagequant (median-cut quantization with light dithering), the file from giflib
/// (GIF89a, a local colour table per frame, NETSCAPE2.0 loop block, delay in centiseconds).
/// Memory is one frame's pixels and indices, whatever the number of frames. The file is
/// written to a hidden temporary beside the target and, by finish(), flushed to the disk,
/// renamed over it and its folder flushed (engine/core/atomic_file.hpp); a writer
/// destroyed before finish() removes its temporary.

#include <cstdint>
#include <string>
#include <variant>

#include "posturelab/core/result.hpp"

struct GifFileType;

namespace posturelab::gui {

class GifWriter {
 public:
  GifWriter() = default;
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;
  ~GifWriter();

  /// Starts `path`: frames of width × height px (1 … 65535), each shown for `delayCentiseconds`
  /// (≥ 1), looping forever. Fails naming the file.
  Result<std::monostate> open(const std::string& path, int width, int height, int delayCentiseconds);
  /// Appends one frame of RGBA8888 pixels (bytes r, g, b, a; `stride` bytes per row).
  Result<std::monostate> addFrame(const std::uint8_t* rgba, int stride);
  /// Closes the file and renames it into place.
  Result<std::monostate> finish();

  int frames() const { return frames_; }

 private:
  void abandon();

  GifFileType* gif_ = nullptr;
  std::string path_, temporary_;
  int width_ = 0, height_ = 0, delay_ = 1, frames_ = 0;
};

}  // namespace posturelab::gui
