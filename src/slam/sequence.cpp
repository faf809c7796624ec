#include "horopter/slam/sequence.hpp"

#include "horopter/detail/grey.hpp"
#include "horopter/detail/tum.hpp"
#include "horopter/error.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace horopter::slam {

namespace fs = std::filesystem;

namespace {

constexpr double kTimeTolerance = 1e-6;  // s: the files are written with 6 decimals

std::vector<fs::path> pngs_in(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError("SequenceFolder: the image folder does not exist", dir.string());
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".png") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<cga::Motord> poses_of(const std::vector<TimedPose>& rows) {
  std::vector<cga::Motord> out;
  out.reserve(rows.size());
  for (const TimedPose& r : rows) out.push_back(r.world_T_head);
  return out;
}

template <class Row>
std::vector<double> times_of(const std::vector<Row>& rows) {
  std::vector<double> out;
  out.reserve(rows.size());
  for (const Row& r : rows) out.push_back(r.time);
  return out;
}

}  // namespace

std::vector<JointSample> read_joints(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw IoError("read_joints: cannot open the file", path.string());
  std::vector<JointSample> rows;
  std::string line;
  if (!std::getline(in, line) || line.rfind("frame,t,pan,tilt,vergence_left,vergence_right", 0) != 0)
    throw IoError("read_joints: the header line must be frame,t,pan,tilt,vergence_left,vergence_right", path.string(),
                  line);
  for (long n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    std::string fields = line;
    std::replace(fields.begin(), fields.end(), ',', ' ');
    std::istringstream ss(fields);
    JointSample j;
    std::string rest;
    if (!(ss >> j.frame >> j.time >> j.pan >> j.tilt >> j.vergence_left >> j.vergence_right) || (ss >> rest))
      throw IoError("read_joints: malformed line " + std::to_string(n), path.string(), line);
    if (!std::isfinite(j.time) || !std::isfinite(j.pan) || !std::isfinite(j.tilt) || !std::isfinite(j.vergence_left) ||
        !std::isfinite(j.vergence_right))
      throw IoError("read_joints: non-finite value on line " + std::to_string(n), path.string(), line);
    rows.push_back(j);
  }
  return rows;
}

SequenceFolder::SequenceFolder(const fs::path& dir) : dir_(dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError("SequenceFolder: the sequence folder does not exist", dir.string());
  lefts_ = pngs_in(dir / "left");
  if (lefts_.empty()) throw IoError("SequenceFolder: no PNG images in the left folder", (dir / "left").string());
  for (const fs::path& l : lefts_)
    if (!fs::is_regular_file(dir / "right" / l.filename(), ec))
      throw IoError("SequenceFolder: a left image has no right image of the same name",
                    (dir / "right" / l.filename()).string());
  const std::size_t n = lefts_.size();
  calibration_ = stereo::read_calibration(dir / "calib.yml", &notes_);
  const cv::Mat first = horopter::detail::read_grey(lefts_.front(), "SequenceFolder");
  stereo::resolve_image_size(calibration_, first.size());

  // Optional per-frame files: one row per image, times agreeing.
  auto check_rows = [&](std::size_t rows, const char* file) {
    if (rows != n)
      throw InvalidArgument("SequenceFolder: " + std::string(file) + " does not hold one row per image",
                            (dir / file).string(), std::to_string(rows) + " rows, " + std::to_string(n) + " images");
  };
  std::vector<std::pair<std::string, std::vector<double>>> clocks;
  if (fs::exists(dir / "groundtruth.txt", ec)) {
    ground_truth_ = read_tum(dir / "groundtruth.txt");
    check_rows(ground_truth_.size(), "groundtruth.txt");
    clocks.emplace_back("groundtruth.txt", times_of(ground_truth_));
  }
  const bool hl = fs::exists(dir / "head_T_left.txt", ec), hr = fs::exists(dir / "head_T_right.txt", ec);
  if (hl != hr)
    throw IoError("SequenceFolder: give both head_T_left.txt and head_T_right.txt or neither", dir.string(),
                  hl ? "head_T_right.txt missing" : "head_T_left.txt missing");
  if (hl) {
    const std::vector<TimedPose> l = read_tum(dir / "head_T_left.txt"), r = read_tum(dir / "head_T_right.txt");
    check_rows(l.size(), "head_T_left.txt");
    check_rows(r.size(), "head_T_right.txt");
    head_T_left_ = poses_of(l);
    head_T_right_ = poses_of(r);
    clocks.emplace_back("head_T_left.txt", times_of(l));
    clocks.emplace_back("head_T_right.txt", times_of(r));
  }
  if (fs::exists(dir / "joints.csv", ec)) {
    joints_ = read_joints(dir / "joints.csv");
    check_rows(joints_.size(), "joints.csv");
    clocks.emplace_back("joints.csv", times_of(joints_));
  }
  if (clocks.empty()) {
    for (std::size_t i = 0; i < n; ++i) times_.push_back(static_cast<double>(i) / 20.0);
    notes_.push_back("the sequence has no time stamps (groundtruth.txt, head_T_left.txt, joints.csv): 20 frames/s assumed");
  } else {
    times_ = clocks.front().second;
    for (std::size_t c = 1; c < clocks.size(); ++c)
      for (std::size_t i = 0; i < n; ++i)
        if (std::abs(clocks[c].second[i] - times_[i]) > kTimeTolerance)
          throw InvalidArgument("SequenceFolder: the times of " + clocks[c].first + " and " + clocks.front().first +
                                    " disagree at frame " + std::to_string(i),
                                dir.string(), std::to_string(clocks[c].second[i]) + " vs " + std::to_string(times_[i]));
  }
  for (std::size_t i = 1; i < n; ++i)
    if (!(times_[i] >= times_[i - 1]))
      throw InvalidArgument("SequenceFolder: the times decrease at frame " + std::to_string(i), dir.string(),
                            std::to_string(times_[i - 1]) + " -> " + std::to_string(times_[i]));

  // The sim's record files: any number of rows, each of a frame of the folder
  // at that frame's time (when the folder has times).
  auto read_records = [&](const char* file, auto reader, auto& out) {
    if (!fs::exists(dir / file, ec)) return;
    auto rows = reader(dir / file);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const long f = rows[k].frame;
      if (f < 0 || f >= static_cast<long>(n))
        throw InvalidArgument("SequenceFolder: " + std::string(file) + " row " + std::to_string(k + 1) +
                                  " names a frame the folder does not have",
                              (dir / file).string(), std::to_string(f));
      if (!clocks.empty() && std::abs(rows[k].t - times_[static_cast<std::size_t>(f)]) > kTimeTolerance)
        throw InvalidArgument("SequenceFolder: the time of " + std::string(file) + " row " + std::to_string(k + 1) +
                                  " is not that of its frame " + std::to_string(f),
                              (dir / file).string(),
                              std::to_string(rows[k].t) + " vs " + std::to_string(times_[static_cast<std::size_t>(f)]));
    }
    out = std::move(rows);
  };
  read_records("objects.csv", camera::read_objects_csv, objects_);
  read_records("lights.csv", camera::read_lights_csv, lights_);
  read_records("commands.csv", camera::read_commands_csv, commands_);
  read_records("events.csv", camera::read_events_csv, events_);

  const bool il = fs::is_directory(dir / "ids_left", ec), ir = fs::is_directory(dir / "ids_right", ec);
  if (il != ir)
    throw IoError("SequenceFolder: give both ids_left/ and ids_right/ or neither", dir.string(),
                  il ? "ids_right missing" : "ids_left missing");
  has_ids_ = il;
  if (has_ids_)
    for (const fs::path& l : lefts_)
      for (const char* side : {"ids_left", "ids_right"})
        if (!fs::is_regular_file(dir / side / l.filename(), ec))
          throw IoError("SequenceFolder: a left image has no id image of the same name",
                        (dir / side / l.filename()).string());
}

double SequenceFolder::time(long i) const {
  if (i < 0 || i >= size()) throw InvalidArgument("SequenceFolder::time: no such frame", dir_.string(), std::to_string(i));
  return times_[static_cast<std::size_t>(i)];
}

StereoFrame SequenceFolder::frame(long i) const {
  if (i < 0 || i >= size()) throw InvalidArgument("SequenceFolder::frame: no such frame", dir_.string(), std::to_string(i));
  const auto k = static_cast<std::size_t>(i);
  StereoFrame f;
  f.index = i;
  f.time = times_[k];
  f.left = horopter::detail::read_grey(lefts_[k], "SequenceFolder::frame");
  f.right = horopter::detail::read_grey(dir_ / "right" / lefts_[k].filename(), "SequenceFolder::frame");
  if (has_rig()) {
    f.head_T_left = head_T_left_[k];
    f.head_T_right = head_T_right_[k];
  }
  if (has_ids_) {
    for (auto [side, out] : {std::pair{"ids_left", &f.left_ids}, std::pair{"ids_right", &f.right_ids}}) {
      const fs::path p = dir_ / side / lefts_[k].filename();
      *out = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
      if (out->empty() || out->type() != CV_8UC1)
        throw IoError("SequenceFolder::frame: the id image is not an 8-bit one-channel PNG", p.string());
      if (out->size() != f.left.size())
        throw InvalidArgument("SequenceFolder::frame: the id image is not of the image's size", p.string(),
                              std::to_string(out->cols) + "x" + std::to_string(out->rows));
    }
  }
  return f;
}

}  // namespace horopter::slam
