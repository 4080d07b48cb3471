// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper: what FFmpeg's own demuxer (libavformat) reads of a video file. Header-only; a
/// test that includes it links the FFmpeg libraries (tests/CMakeLists.txt: <libavformat/…>).

#include <QString>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
}

namespace posturelab::testing {

/// A video file's first video stream: codec, pixel format, size and the number of its packets
/// (one per frame for the encoders used here).
struct VideoProbe {
  bool opened = false;
  QString codec, pixelFormat;
  int width = 0, height = 0, frames = 0;
};

inline VideoProbe probeVideo(const QString& path) {
  VideoProbe result;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.toUtf8().constData(), nullptr, nullptr) < 0) return result;
  if (avformat_find_stream_info(format, nullptr) >= 0) {
    const int stream = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (stream >= 0) {
      const AVCodecParameters* parameters = format->streams[stream]->codecpar;
      result.opened = true;
      result.codec = QString::fromUtf8(avcodec_get_name(parameters->codec_id));
      const char* pixels = av_get_pix_fmt_name(static_cast<AVPixelFormat>(parameters->format));
      result.pixelFormat = pixels ? QString::fromUtf8(pixels) : QString();
      result.width = parameters->width;
      result.height = parameters->height;
      AVPacket* packet = av_packet_alloc();
      while (av_read_frame(format, packet) >= 0) {
        if (packet->stream_index == stream) ++result.frames;
        av_packet_unref(packet);
      }
      av_packet_free(&packet);
    }
  }
  avformat_close_input(&format);
  return result;
}

}  // namespace posturelab::testing
