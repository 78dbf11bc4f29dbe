// A video encoder writing BGR frames into a container file through FFmpeg (libavcodec, libavformat,
// libswscale for BGR -> YUV), the libraries opened at run time on the first encoder.
// Source: FFmpeg's encode/mux API documentation (doc/examples/mux.c).
#include "sim/render/ffmpeg_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <stdexcept>
#include <string>
#include <string_view>

#include "sim/render/shared_library.h"

namespace dsloc {
namespace {

// The FFmpeg functions dsloc calls, loaded from libavformat (with libavcodec and libavutil, which
// it depends on) and libswscale on first use; the sonames follow the headers' major versions.
struct AvApi {
// clang-format off
#define DSLOC_AV_FUNCTIONS(X) \
  X(av_d2q) \
  X(av_dict_free) \
  X(av_dict_set) \
  X(av_frame_alloc) \
  X(av_frame_free) \
  X(av_frame_get_buffer) \
  X(av_frame_make_writable) \
  X(av_interleaved_write_frame) \
  X(av_log_set_level) \
  X(av_packet_alloc) \
  X(av_packet_free) \
  X(av_packet_rescale_ts) \
  X(av_strerror) \
  X(av_write_trailer) \
  X(avcodec_alloc_context3) \
  X(avcodec_find_encoder_by_name) \
  X(avcodec_free_context) \
  X(avcodec_open2) \
  X(avcodec_parameters_from_context) \
  X(avcodec_receive_packet) \
  X(avcodec_send_frame) \
  X(avformat_alloc_output_context2) \
  X(avformat_free_context) \
  X(avformat_new_stream) \
  X(avformat_write_header) \
  X(avio_closep) \
  X(avio_open) \
  X(sws_freeContext) \
  X(sws_getContext) \
  X(sws_scale)
// clang-format on
#define DSLOC_DECLARE(f) decltype(&::f) f = nullptr;
  DSLOC_AV_FUNCTIONS(DSLOC_DECLARE)
#undef DSLOC_DECLARE
};

std::string Soname(const char* name, int major) {
  return std::string("lib") + name + ".so." + std::to_string(major);
}

const AvApi& Av() {
  static const SharedLibrary format(
      Soname("avformat", LIBAVFORMAT_VERSION_MAJOR),
      "libavformat" + std::to_string(LIBAVFORMAT_VERSION_MAJOR) + " (Debian package)");
  static const SharedLibrary scale(
      Soname("swscale", LIBSWSCALE_VERSION_MAJOR),
      "libswscale" + std::to_string(LIBSWSCALE_VERSION_MAJOR) + " (Debian package)");
  static const AvApi api = [] {
    AvApi a;
#define DSLOC_LOAD(f)                                                                    \
  a.f = std::string_view(#f).substr(0, 4) == "sws_" ? scale.Function<decltype(&::f)>(#f) \
                                                    : format.Function<decltype(&::f)>(#f);
    DSLOC_AV_FUNCTIONS(DSLOC_LOAD)
#undef DSLOC_LOAD
    return a;
  }();
  return api;
}
#undef DSLOC_AV_FUNCTIONS

std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  Av().av_strerror(code, text, sizeof text);
  return text;
}

void Check(int code, const std::string& what) {
  if (code < 0) throw std::runtime_error(what + ": " + AvError(code));
}

}  // namespace

struct FfmpegEncoder::Impl {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scale = nullptr;
  bool file_open = false;
  bool finished = false;
  std::int64_t next_pts = 0;
  int width = 0, height = 0;

  ~Impl() {
    // Nothing was allocated when loading FFmpeg failed (Av() would throw again here).
    if (format == nullptr && codec == nullptr && frame == nullptr && packet == nullptr) return;
    Av().sws_freeContext(scale);
    Av().av_packet_free(&packet);
    Av().av_frame_free(&frame);
    Av().avcodec_free_context(&codec);
    if (file_open) Av().avio_closep(&format->pb);
    Av().avformat_free_context(format);
  }

  // Sends `f` (nullptr: flush) and writes every packet the encoder returns.
  void Encode(const AVFrame* f) {
    Check(Av().avcodec_send_frame(codec, f), "encoding a frame");
    for (;;) {
      const int got = Av().avcodec_receive_packet(codec, packet);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      Check(got, "encoding a frame");
      Av().av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      Check(Av().av_interleaved_write_frame(format, packet), "writing a packet");
    }
  }
};

FfmpegEncoder::FfmpegEncoder(const EncoderSpec& spec) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  // FFmpeg's log is process-wide; only its errors reach stderr (x264 prints statistics at info).
  Av().av_log_set_level(AV_LOG_ERROR);
  m.width = spec.width;
  m.height = spec.height;
  Check(Av().avformat_alloc_output_context2(&m.format, nullptr, nullptr, spec.path.c_str()),
        "no container for " + spec.path);
  const AVCodec* encoder = Av().avcodec_find_encoder_by_name(spec.encoder.c_str());
  if (encoder == nullptr) throw std::runtime_error("FFmpeg has no " + spec.encoder + " encoder");
  m.stream = Av().avformat_new_stream(m.format, nullptr);
  m.codec = Av().avcodec_alloc_context3(encoder);
  m.frame = Av().av_frame_alloc();
  m.packet = Av().av_packet_alloc();
  if (m.stream == nullptr || m.codec == nullptr || m.frame == nullptr || m.packet == nullptr) {
    throw std::runtime_error("out of memory opening the " + spec.encoder + " encoder");
  }
  const AVRational rate = Av().av_d2q(spec.fps, 65535);
  m.codec->width = spec.width;
  m.codec->height = spec.height;
  m.codec->time_base = av_inv_q(rate);
  m.codec->framerate = rate;
  m.codec->pix_fmt = spec.encoder == "mjpeg" ? AV_PIX_FMT_YUVJ420P : AV_PIX_FMT_YUV420P;
  m.codec->thread_count = spec.threads;
  if (spec.encoder == "mpeg4" || spec.encoder == "mjpeg") {
    m.codec->bit_rate = 0;  // fixed quality below, not a bit rate
    m.codec->flags |= AV_CODEC_FLAG_QSCALE;
    m.codec->global_quality = FF_QP2LAMBDA * 4;
  }
  if (m.format->oformat->flags & AVFMT_GLOBALHEADER) {
    m.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  AVDictionary* options = nullptr;
  if (!spec.preset.empty()) Av().av_dict_set(&options, "preset", spec.preset.c_str(), 0);
  const int opened = Av().avcodec_open2(m.codec, encoder, &options);
  Av().av_dict_free(&options);
  Check(opened, "cannot open the " + spec.encoder + " encoder");
  m.stream->time_base = m.codec->time_base;
  m.stream->avg_frame_rate = rate;
  Check(Av().avcodec_parameters_from_context(m.stream->codecpar, m.codec), "encoder parameters");
  m.frame->format = m.codec->pix_fmt;
  m.frame->width = spec.width;
  m.frame->height = spec.height;
  Check(Av().av_frame_get_buffer(m.frame, 0), "frame buffer");
  m.scale = Av().sws_getContext(spec.width, spec.height, AV_PIX_FMT_BGR24, spec.width, spec.height,
                                m.codec->pix_fmt, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (m.scale == nullptr) throw std::runtime_error("no BGR -> YUV conversion for this size");
  Check(Av().avio_open(&m.format->pb, spec.path.c_str(), AVIO_FLAG_WRITE),
        "cannot create " + spec.path);
  m.file_open = true;
  Check(Av().avformat_write_header(m.format, nullptr), "writing the header of " + spec.path);
}

FfmpegEncoder::~FfmpegEncoder() = default;

void FfmpegEncoder::Write(const cv::Mat& bgr) {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error("FfmpegEncoder::Write after Finish");
  if (bgr.type() != CV_8UC3 || bgr.cols != m.width || bgr.rows != m.height) {
    throw std::invalid_argument("a video frame must be 8-bit BGR of " + std::to_string(m.width) +
                                "x" + std::to_string(m.height));
  }
  Check(Av().av_frame_make_writable(m.frame), "frame buffer");
  const std::uint8_t* src[1] = {bgr.data};
  const int stride[1] = {static_cast<int>(bgr.step[0])};
  Av().sws_scale(m.scale, src, stride, 0, m.height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.next_pts++;
  m.Encode(m.frame);
}

void FfmpegEncoder::Finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.Encode(nullptr);
  Check(Av().av_write_trailer(m.format), "writing the trailer");
  m.file_open = false;
  Check(Av().avio_closep(&m.format->pb), "closing the file");
  m.finished = true;  // only once everything is written: a failed Finish fails again
}

}  // namespace dsloc
