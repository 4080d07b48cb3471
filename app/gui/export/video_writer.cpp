// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/video_writer.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "posturelab/core/temporary_files.hpp"

namespace posturelab::gui {
namespace {

std::string avError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

/// The hidden sibling ".name.tmp-<pid>" of `path`.
std::string temporaryFor(const std::string& path) {
  const std::filesystem::path target(path);
  return (target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()))).string();
}

}  // namespace

VideoWriter::~VideoWriter() { abandon(); }

Result<std::monostate> VideoWriter::open(const std::string& path, VideoCodec codec, int width, int height, double fps) {
  abandon();
  av_log_set_level(AV_LOG_ERROR);  // the encoders' statistics are not for a user's terminal
  if (width < 16 || height < 16 || width % 2 != 0 || height % 2 != 0)
    return fail(path + ": the frame size must be even and at least 16 px a side");
  if (!(fps > 0.0)) return fail(path + ": the frame rate must be positive");
  path_ = path;
  temporary_ = temporaryFor(path);
  width_ = width;
  height_ = height;
  frames_ = 0;
  const char* encoderName = codec == VideoCodec::H264 ? "libx264" : "libvpx-vp9";
  const AVCodec* encoder = avcodec_find_encoder_by_name(encoderName);
  if (encoder == nullptr) return fail(path + ": this FFmpeg has no " + encoderName + " encoder");
  const char* container = codec == VideoCodec::H264 ? "mp4" : "webm";
  if (int error = avformat_alloc_output_context2(&format_, nullptr, container, temporary_.c_str()); error < 0)
    return fail(path + ": " + avError(error));
  codec_ = avcodec_alloc_context3(encoder);
  stream_ = avformat_new_stream(format_, nullptr);
  frame_ = av_frame_alloc();
  packet_ = av_packet_alloc();
  if (codec_ == nullptr || stream_ == nullptr || frame_ == nullptr || packet_ == nullptr) {
    abandon();
    return fail(FailureKind::Memory, path + ": out of memory");
  }
  // frame k at t = k/fps: the time base is 1/fps as a rational (30 → 1/30, 29.97 → 100/2997)
  const AVRational rate = av_d2q(fps, 100000);
  codec_->width = width;
  codec_->height = height;
  codec_->pix_fmt = AV_PIX_FMT_YUV420P;
  codec_->time_base = av_inv_q(rate);
  codec_->framerate = rate;
  codec_->gop_size = std::max(1, static_cast<int>(fps * 2));  // a key frame every 2 s: seekable
  codec_->thread_count = 1;
  if (format_->oformat->flags & AVFMT_GLOBALHEADER) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (codec == VideoCodec::H264) {
    // Fast enough for the 2 s target of an 8 s run at 1280×720 (tests/bench/gui): ultrafast
    // with CABAC and B-frames put back. Measured on the paper run: 1.65 s and 1.3 MB
    // (ultrafast alone 1.49 s and 1.6 MB; superfast 2.0 s and 0.47 MB).
    av_opt_set(codec_->priv_data, "preset", "ultrafast", 0);
    av_opt_set(codec_->priv_data, "tune", "animation", 0);
    av_opt_set(codec_->priv_data, "x264-params", "cabac=1:bframes=3", 0);
    av_opt_set(codec_->priv_data, "crf", "20", 0);
  } else {
    av_opt_set(codec_->priv_data, "deadline", "realtime", 0);
    av_opt_set(codec_->priv_data, "cpu-used", "8", 0);
    av_opt_set(codec_->priv_data, "crf", "32", 0);
    codec_->bit_rate = 0;  // constant quality
  }
  if (int error = avcodec_open2(codec_, encoder, nullptr); error < 0) {
    abandon();
    return fail(path + ": cannot open the " + encoderName + " encoder (" + avError(error) + ")");
  }
  avcodec_parameters_from_context(stream_->codecpar, codec_);
  stream_->time_base = codec_->time_base;
  stream_->avg_frame_rate = rate;
  frame_->format = AV_PIX_FMT_YUV420P;
  frame_->width = width;
  frame_->height = height;
  if (int error = av_frame_get_buffer(frame_, 0); error < 0) {
    abandon();
    return fail(FailureKind::Memory, path + ": " + avError(error));
  }
  scaler_ = sws_getContext(width, height, AV_PIX_FMT_BGRA, width, height, AV_PIX_FMT_YUV420P, SWS_POINT, nullptr,
                           nullptr, nullptr);
  if (scaler_ == nullptr) {
    abandon();
    return fail(path + ": no colour conversion to yuv420p");
  }
  rememberTemporaryFile(temporary_);
  if (int error = avio_open(&format_->pb, temporary_.c_str(), AVIO_FLAG_WRITE); error < 0) {
    abandon();
    return fail(FailureKind::Io, path + ": cannot write " + temporary_ + " (" + avError(error) + ")");
  }
  AVDictionary* options = nullptr;
  if (codec == VideoCodec::H264) av_dict_set(&options, "movflags", "+faststart", 0);  // playable while loading
  const int header = avformat_write_header(format_, &options);
  av_dict_free(&options);
  if (header < 0) {
    abandon();
    return fail(FailureKind::Io, path + ": " + avError(header));
  }
  return std::monostate{};
}

Result<std::monostate> VideoWriter::addFrame(const std::uint8_t* bgra, int stride) {
  if (format_ == nullptr) return fail("the video is not open");
  if (int error = av_frame_make_writable(frame_); error < 0) return fail(FailureKind::Memory, path_ + ": " + avError(error));
  const std::uint8_t* source[1] = {bgra};
  const int strides[1] = {stride};
  sws_scale(scaler_, source, strides, 0, height_, frame_->data, frame_->linesize);
  frame_->pts = frames_;
  if (auto encoded = encode(frame_); !encoded) return encoded;
  ++frames_;
  return std::monostate{};
}

Result<std::monostate> VideoWriter::encode(AVFrame* frame) {
  if (int error = avcodec_send_frame(codec_, frame); error < 0) return fail(path_ + ": encoding: " + avError(error));
  for (;;) {
    const int received = avcodec_receive_packet(codec_, packet_);
    if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return std::monostate{};
    if (received < 0) return fail(path_ + ": encoding: " + avError(received));
    av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
    packet_->stream_index = stream_->index;
    const int written = av_interleaved_write_frame(format_, packet_);
    if (written < 0) return fail(FailureKind::Io, path_ + ": writing: " + avError(written));
  }
}

Result<std::monostate> VideoWriter::finish() {
  if (format_ == nullptr) return fail("the video is not open");
  if (auto flushed = encode(nullptr); !flushed) {
    abandon();
    return flushed;
  }
  if (int error = av_write_trailer(format_); error < 0) {
    abandon();
    return fail(FailureKind::Io, path_ + ": writing: " + avError(error));
  }
  const bool closed = format_->pb->error == 0;
  close();
  // flushed to the disk before the rename, like every atomic write (engine/core/atomic_file.hpp)
  const int fd = ::open(temporary_.c_str(), O_RDONLY | O_CLOEXEC);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  if (fd >= 0) ::close(fd);
  std::error_code error;
  if (closed && synced) std::filesystem::rename(temporary_, path_, error);
  if (!closed || !synced || error) {
    std::filesystem::remove(temporary_, error);
    forgetTemporaryFile(temporary_);
    temporary_.clear();
    return fail(FailureKind::Io,
                path_ + ": the file could not be written" + (error ? " (" + error.message() + ")" : std::string()));
  }
  forgetTemporaryFile(temporary_);
  temporary_.clear();
  return std::monostate{};
}

void VideoWriter::close() {
  if (format_ != nullptr && format_->pb != nullptr) avio_closep(&format_->pb);
  sws_freeContext(scaler_);
  scaler_ = nullptr;
  av_packet_free(&packet_);
  av_frame_free(&frame_);
  avcodec_free_context(&codec_);
  avformat_free_context(format_);
  format_ = nullptr;
  stream_ = nullptr;
}

void VideoWriter::abandon() {
  close();
  if (!temporary_.empty()) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
    forgetTemporaryFile(temporary_);
    temporary_.clear();
  }
}

}  // namespace posturelab::gui
