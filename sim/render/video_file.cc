// An MP4 (or MKV/AVI) file written through OpenCV's VideoWriter with the FFmpeg backend.
// Source: OpenCV videoio (cv::VideoWriter, CAP_FFMPEG).
#include "sim/render/video_file.h"

#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <opencv2/videoio.hpp>
#include <system_error>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"
#include "sim/render/frame_renderer.h"
#include "sim/render/mp4_faststart.h"

namespace dsloc {
namespace {

constexpr std::array<const char*, 5> kContainers = {".mp4", ".m4v", ".mov", ".mkv", ".avi"};

int FourccOf(const std::string& codec) {
  if (codec == "mp4v") return cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  if (codec == "avc1") return cv::VideoWriter::fourcc('a', 'v', 'c', '1');
  if (codec == "mjpg") return cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  return 0;
}

}  // namespace

struct VideoFile::Impl {
  cv::VideoWriter writer;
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
  if (FourccOf(spec.codec) == 0) {
    return "unknown codec '" + spec.codec + "' (use mp4v, avc1 or mjpg)";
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
  impl_->writer.open(temp_, cv::CAP_FFMPEG, FourccOf(spec.codec), spec.fps,
                     cv::Size(spec.width, spec.height), true);
  if (!impl_->writer.isOpened()) {
    std::filesystem::remove(temp_, ec);
    if (spec.codec == "avc1") {
      throw InputError("cannot write " + spec.path +
                       ": OpenCV's FFmpeg backend has no H.264 encoder (avc1); install an FFmpeg "
                       "with libx264 (Debian 12: libavcodec59), or write MPEG-4 Part 2 with "
                       "--codec mp4v (plays in VLC, not in browsers)");
    }
    throw InputError("cannot open a " + spec.codec + " video encoder for " + spec.path +
                     " (codec not available in this OpenCV/FFmpeg build, or container mismatch)");
  }
}

VideoFile::~VideoFile() {
  if (!committed_) {
    impl_->writer.release();
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void VideoFile::Write(const cv::Mat& bgr) {
  impl_->writer.write(bgr);
  ++frames_;
}

void VideoFile::Commit() {
  impl_->writer.release();
  std::error_code ec;
  // OpenCV's FFmpeg writer puts the metadata last; browsers start sooner with it first.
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
