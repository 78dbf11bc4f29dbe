// An MP4 (or MKV/AVI) file written through FFmpeg (sim/render/ffmpeg_encoder.h) under a temporary
// name. Source: sim/render/README.md (video_file.h).
#include "sim/render/video_file.h"

#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"
#include "sim/render/ffmpeg_encoder.h"
#include "sim/render/frame_renderer.h"
#include "sim/render/mp4_faststart.h"
#include "sim/render/shared_library.h"

namespace dsloc {
namespace {

constexpr std::array<const char*, 5> kContainers = {".mp4", ".m4v", ".mov", ".mkv", ".avi"};

constexpr std::array<const char*, 10> kPresets = {"ultrafast", "superfast", "veryfast", "faster",
                                                  "fast",      "medium",    "slow",     "slower",
                                                  "veryslow",  "placebo"};

// The FFmpeg encoder behind a codec name; empty for an unknown name.
std::string EncoderOf(const std::string& codec) {
  if (codec == "avc1") return "libx264";
  if (codec == "mp4v") return "mpeg4";
  if (codec == "mjpg") return "mjpeg";
  return "";
}

}  // namespace

struct VideoFile::Impl {
  std::unique_ptr<FfmpegEncoder> encoder;
};

std::string CodecDescription(const std::string& codec) {
  if (codec == "avc1") return "H.264";
  if (codec == "mp4v") return "MPEG-4 Part 2";
  if (codec == "mjpg") return "Motion JPEG";
  return "unknown";
}

std::string VideoSpecProblem(const VideoSpec& spec) {
  std::error_code ec;
  if (std::filesystem::is_directory(spec.path, ec)) {
    return "cannot write " + spec.path + ": it is a folder, not a video file";
  }
  const std::string ext = std::filesystem::path(spec.path).extension().string();
  bool known = false;
  for (const char* c : kContainers) known = known || ext == c;
  if (!known) {
    return "video file " + spec.path +
           ": unknown container extension (use .mp4, .m4v, .mov, .mkv or .avi)";
  }
  if (EncoderOf(spec.codec).empty()) {
    return "unknown codec '" + spec.codec + "' (use mp4v, avc1 or mjpg)";
  }
  bool preset = false;
  for (const char* p : kPresets) preset = preset || spec.preset == p;
  if (!preset) {
    return "unknown H.264 preset '" + spec.preset +
           "' (use ultrafast, superfast, veryfast, faster, fast, medium, slow, slower, veryslow "
           "or placebo)";
  }
  if (spec.threads < 0 || spec.threads > kMaxEncoderThreads) {
    return "encoder threads must be an integer in [0, " + std::to_string(kMaxEncoderThreads) +
           "] (0: the encoder chooses)";
  }
  if (!(spec.fps > 0.0) || !std::isfinite(spec.fps) || spec.fps > 1000.0) {
    return "fps must be a finite number in (0, 1000]";
  }
  return FrameSizeProblem(spec.width, spec.height);
}

VideoFile::VideoFile(const VideoSpec& spec) : impl_(std::make_unique<Impl>()), spec_(spec) {
  const std::string problem = VideoSpecProblem(spec);
  if (!problem.empty()) throw InputError(problem);
  // Symlinks are followed (the resolved file is replaced); a device or FIFO is refused: FFmpeg
  // seeks in the container it writes.
  const OutputTarget out = ResolveOutput(spec.path);
  if (out.direct) {
    throw InputError("cannot write " + spec.path +
                     ": a video goes to a regular file, not a device or FIFO");
  }
  const std::filesystem::path target = out.path;
  target_ = target.string();
  std::filesystem::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError("cannot write " + spec.path + ": folder " + dir.string() + " does not exist");
  }
  if (std::filesystem::is_directory(target, ec)) {
    throw InputError("cannot write " + spec.path + ": it is a folder");
  }
  // Same folder (rename stays on one file system), same extension (FFmpeg picks the container).
  temp_ = (dir / ("." + target.stem().string() + ".partial-" + std::to_string(::getpid()) +
                  target.extension().string()))
              .string();
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError("cannot write " + spec.path + ": folder " + dir.string() + " is not writable");
  }
  const std::string encoder = EncoderOf(spec.codec);
  try {
    impl_->encoder = std::make_unique<FfmpegEncoder>(
        EncoderSpec{temp_, encoder, spec.fps, spec.width, spec.height,
                    spec.codec == "avc1" ? spec.preset : std::string(), spec.threads});
  } catch (const LibraryLoadError& e) {  // FFmpeg itself is missing: what to install
    impl_->encoder.reset();
    std::filesystem::remove(temp_, ec);
    throw InputError("cannot write " + spec.path + ": " + e.what());
  } catch (const std::runtime_error& e) {
    impl_->encoder.reset();
    std::filesystem::remove(temp_, ec);
    if (spec.codec == "avc1") {
      throw InputError("cannot write " + spec.path + ": " + e.what() +
                       "; H.264 (avc1) needs an FFmpeg with libx264 (Debian 12: libavcodec59), "
                       "or write MPEG-4 Part 2 with --codec mp4v (plays in VLC, not in browsers)");
    }
    throw InputError("cannot open a " + spec.codec + " video encoder for " + spec.path + ": " +
                     e.what() +
                     " (codec not available in this FFmpeg build, or container mismatch)");
  }
}

VideoFile::~VideoFile() {
  if (!committed_) {
    impl_->encoder.reset();
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void VideoFile::Write(const cv::Mat& bgr) {
  if (!impl_->encoder) throw std::logic_error("VideoFile::Write after Commit");
  impl_->encoder->Write(bgr);
  ++frames_;
}

void VideoFile::Commit() {
  if (!impl_->encoder) throw std::logic_error("VideoFile::Commit twice or after a failed Commit");
  std::error_code ec;
  try {
    impl_->encoder->Finish();
  } catch (const std::runtime_error& e) {
    impl_->encoder.reset();
    std::filesystem::remove(temp_, ec);
    throw InputError("cannot write " + spec_.path + ": " + e.what());
  }
  impl_->encoder.reset();
  // FFmpeg's MP4 muxer puts the metadata last by default; browsers start sooner with it first.
  const std::string ext = std::filesystem::path(spec_.path).extension().string();
  if (ext == ".mp4" || ext == ".m4v" || ext == ".mov") {
    try {
      MoveMetadataToFront(temp_);
    } catch (const std::exception& e) {
      std::filesystem::remove(temp_, ec);
      throw InputError("cannot write " + spec_.path + ": " + e.what());
    }
  }
  std::filesystem::rename(temp_, target_, ec);
  if (ec) {
    std::filesystem::remove(temp_, ec);
    throw InputError("cannot write " + spec_.path + ": rename failed");
  }
  committed_ = true;
}

}  // namespace dsloc
