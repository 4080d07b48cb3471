// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Video files written in-process with Debian's FFmpeg libraries, one frame at a time (memory
/// is one frame, whatever the length): `.mp4` is H.264 (libx264, yuv420p, the form browsers and
/// presentation programs play; moov atom at the front), `.webm` is VP9 (libvpx-vp9, yuv420p).
/// Frames are converted from 32-bit BGRA (QImage::Format_RGB32 / ARGB32 in memory) by libswscale.
/// The file is written to a hidden temporary beside the target (remembered for removal on an
/// interrupt, engine/core/temporary_files.hpp), flushed to the disk and renamed over the target
/// by finish(); a writer destroyed before finish() removes its temporary.

#include <cstdint>
#include <string>
#include <variant>

#include "posturelab/core/result.hpp"

struct AVFormatContext;
struct AVCodecContext;
struct AVFrame;
struct AVPacket;
struct AVStream;
struct SwsContext;

namespace posturelab::gui {

enum class VideoCodec { H264, Vp9 };

class VideoWriter {
 public:
  VideoWriter() = default;
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  ~VideoWriter();

  /// Starts `path`: frames of width × height px (even, ≥ 16), `fps` frames per second (> 0).
  /// Fails naming the file or the encoder that is missing.
  Result<std::monostate> open(const std::string& path, VideoCodec codec, int width, int height, double fps);
  /// Encodes one frame of BGRA pixels (`stride` bytes per row); its time is frames()/fps.
  Result<std::monostate> addFrame(const std::uint8_t* bgra, int stride);
  /// Flushes the encoder, closes the file and renames it into place.
  Result<std::monostate> finish();

  int frames() const { return frames_; }

 private:
  Result<std::monostate> encode(AVFrame* frame);  ///< null: flush
  void close();
  void abandon();

  AVFormatContext* format_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVStream* stream_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  SwsContext* scaler_ = nullptr;
  std::string path_, temporary_;
  int width_ = 0, height_ = 0, frames_ = 0;
};

}  // namespace posturelab::gui
