// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/gif_writer.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <gif_lib.h>
#include <libimagequant.h>

#include "posturelab/core/atomic_file.hpp"
#include "posturelab/core/temporary_files.hpp"

namespace posturelab::gui {
namespace {

/// libimagequant's speed, 1 (best) … 10 (fastest): 6 keeps a 1114 × 555 frame near 30 ms.
constexpr int kQuantizeSpeed = 6;
/// Dithering of the remapped frame, 0 … 1: light, the workspace is mostly flat colour.
constexpr float kDitheringLevel = 0.5f;
/// Largest side a GIF can state [px].
constexpr int kMaxGifSide = 65535;

std::string gifError(int code) {
  const char* text = GifErrorString(code);
  return text != nullptr ? text : "giflib error " + std::to_string(code);
}

struct LiqAttr {
  void operator()(liq_attr* p) const { liq_attr_destroy(p); }
};
struct LiqImage {
  void operator()(liq_image* p) const { liq_image_destroy(p); }
};
struct LiqResult {
  void operator()(liq_result* p) const { liq_result_destroy(p); }
};
struct GifMap {
  void operator()(ColorMapObject* p) const { GifFreeMapObject(p); }
};

}  // namespace

GifWriter::~GifWriter() { abandon(); }

void GifWriter::abandon() {
  if (gif_ != nullptr) {
    int ignored = 0;
    EGifCloseFile(gif_, &ignored);
    gif_ = nullptr;
  }
  if (!temporary_.empty()) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
    forgetTemporaryFile(temporary_);
    temporary_.clear();
  }
}

Result<std::monostate> GifWriter::open(const std::string& path, int width, int height, int delayCentiseconds) {
  abandon();
  if (width < 1 || height < 1 || width > kMaxGifSide || height > kMaxGifSide)
    return fail(path + ": a GIF frame must be 1 … 65535 px on each side (got " + std::to_string(width) + " × " +
                std::to_string(height) + ")");
  path_ = path;
  width_ = width;
  height_ = height;
  delay_ = std::max(1, delayCentiseconds);
  frames_ = 0;
  const std::filesystem::path target(path);
  std::random_device seed;
  temporary_ = (target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(seed()))).string();
  rememberTemporaryFile(temporary_);
  // Mode 0666 less the umask, as every other file the workbench writes (EGifOpenFileName
  // would create it 0600).
  const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    const std::string reason = std::strerror(errno);
    forgetTemporaryFile(temporary_);
    temporary_.clear();
    return fail(path + ": cannot write (" + reason + ")");
  }
  int error = 0;
  gif_ = EGifOpenFileHandle(fd, &error);  // owns fd from here: EGifCloseFile closes it
  if (gif_ == nullptr) {
    ::close(fd);
    abandon();
    return fail(path + ": cannot write (" + gifError(error) + ")");
  }
  EGifSetGifVersion(gif_, true);
  // The screen has no global colour table: every frame brings its own.
  if (EGifPutScreenDesc(gif_, width, height, 8, 0, nullptr) != GIF_OK) {
    const std::string reason = gifError(gif_->Error);
    abandon();
    return fail(path + ": cannot write (" + reason + ")");
  }
  // NETSCAPE2.0 application block: loop count 0 = forever.
  unsigned char loop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) != GIF_OK ||
      EGifPutExtensionBlock(gif_, 11, "NETSCAPE2.0") != GIF_OK || EGifPutExtensionBlock(gif_, 3, loop) != GIF_OK ||
      EGifPutExtensionTrailer(gif_) != GIF_OK) {
    const std::string reason = gifError(gif_->Error);
    abandon();
    return fail(path + ": cannot write (" + reason + ")");
  }
  return std::monostate{};
}

Result<std::monostate> GifWriter::addFrame(const std::uint8_t* rgba, int stride) {
  if (gif_ == nullptr) return fail(path_ + ": the GIF is not open");
  std::unique_ptr<liq_attr, LiqAttr> attr(liq_attr_create());
  if (!attr) return fail(path_ + ": out of memory for the palette");
  liq_set_speed(attr.get(), kQuantizeSpeed);
  std::vector<void*> rows(static_cast<std::size_t>(height_));
  for (int y = 0; y < height_; ++y)
    rows[static_cast<std::size_t>(y)] =
        const_cast<std::uint8_t*>(rgba + static_cast<std::ptrdiff_t>(y) * stride);  // liq only reads
  std::unique_ptr<liq_image, LiqImage> image(liq_image_create_rgba_rows(attr.get(), rows.data(), width_, height_, 0.0));
  if (!image) return fail(path_ + ": cannot quantize frame " + std::to_string(frames_ + 1));
  liq_result* quantized = nullptr;
  if (liq_image_quantize(image.get(), attr.get(), &quantized) != LIQ_OK || quantized == nullptr)
    return fail(path_ + ": cannot quantize frame " + std::to_string(frames_ + 1));
  std::unique_ptr<liq_result, LiqResult> result(quantized);
  liq_set_dithering_level(result.get(), kDitheringLevel);
  std::vector<GifByteType> indices(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
  if (liq_write_remapped_image(result.get(), image.get(), indices.data(), indices.size()) != LIQ_OK)
    return fail(path_ + ": cannot remap frame " + std::to_string(frames_ + 1));
  const liq_palette* palette = liq_get_palette(result.get());

  // GIF colour tables have 2^k entries; unused ones stay black.
  std::unique_ptr<ColorMapObject, GifMap> map(GifMakeMapObject(256, nullptr));
  if (!map) return fail(path_ + ": out of memory for the colour table");
  for (unsigned k = 0; k < 256; ++k) {
    map->Colors[k] = GifColorType{0, 0, 0};
    if (k < palette->count)
      map->Colors[k] = GifColorType{palette->entries[k].r, palette->entries[k].g, palette->entries[k].b};
  }
  GraphicsControlBlock control{};
  control.DisposalMode = DISPOSE_DO_NOT;
  control.UserInputFlag = false;
  control.DelayTime = delay_;
  control.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType extension[4];
  const auto length = EGifGCBToExtension(&control, extension);
  auto failed = [&]() -> Result<std::monostate> {
    const std::string reason = gifError(gif_->Error);
    abandon();
    return fail(path_ + ": write failed at frame " + std::to_string(frames_ + 1) + " (" + reason + ")");
  };
  if (EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), extension) != GIF_OK) return failed();
  if (EGifPutImageDesc(gif_, 0, 0, width_, height_, false, map.get()) != GIF_OK) return failed();
  for (int y = 0; y < height_; ++y)
    if (EGifPutLine(gif_, indices.data() + static_cast<std::ptrdiff_t>(y) * width_, width_) != GIF_OK) return failed();
  ++frames_;
  return std::monostate{};
}

Result<std::monostate> GifWriter::finish() {
  if (gif_ == nullptr) return fail(path_ + ": the GIF is not open");
  if (frames_ == 0) {
    abandon();
    return fail(path_ + ": no frames");
  }
  int error = 0;
  const int closed = EGifCloseFile(gif_, &error);  // flushes, closes and frees, even on error
  gif_ = nullptr;
  if (closed != GIF_OK) {
    const std::string reason = gifError(error);
    abandon();
    return fail(path_ + ": write failed (" + reason + ")");
  }
  // fsync of the file, rename, fsync of the folder (engine/core/atomic_file.hpp)
  if (auto moved = moveIntoPlaceDurably(temporary_, path_); !moved) {
    abandon();
    return moved.failure();
  }
  forgetTemporaryFile(temporary_);
  temporary_.clear();
  return std::monostate{};
}

}  // namespace posturelab::gui
