#include "horopter/recognition/cascade_xml.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include <opencv2/core/persistence.hpp>

#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/storage_text.hpp"
#include "horopter/error.hpp"

namespace horopter::recognition {
namespace {

const char* mode_name(HaarMode m) {
  switch (m) {
    case HaarMode::Basic: return "BASIC";
    case HaarMode::Core: return "CORE";
    case HaarMode::All: return "ALL";
  }
  return "BASIC";
}

}  // namespace

std::string cascade_xml_string(const CascadeModel& model) {
  model.validate();
  const bool haar = model.type == CascadeFeatureType::Haar;
  cv::FileStorage fs(".xml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << "cascade" << "{";
  fs << "stageType" << "BOOST";
  fs << "featureType" << (haar ? "HAAR" : "LBP");
  fs << "height" << model.window.height;
  fs << "width" << model.window.width;
  int max_weak = 0;
  for (const auto& s : model.stages) max_weak = std::max(max_weak, static_cast<int>(s.weak.size()));
  fs << "stageParams" << "{";
  fs << "boostType" << "GAB";
  fs << "minHitRate" << model.params.min_hit_rate;
  fs << "maxFalseAlarm" << model.params.max_false_alarm;
  fs << "weightTrimRate" << model.params.weight_trim_rate;
  fs << "maxDepth" << 1;
  fs << "maxWeakCount" << std::max(max_weak, model.params.max_weak_count);
  fs << "}";
  fs << "featureParams" << "{";
  fs << "maxCatCount" << (haar ? 0 : 256);
  fs << "featSize" << 1;
  if (haar) fs << "mode" << mode_name(model.haar_mode);
  fs << "}";
  fs << "stageNum" << static_cast<int>(model.stages.size());
  fs << "stages" << "[";
  for (const auto& s : model.stages) {
    fs << "{";
    fs << "maxWeakCount" << static_cast<int>(s.weak.size());
    fs << "stageThreshold" << static_cast<double>(s.threshold);
    fs << "weakClassifiers" << "[";
    for (const auto& k : s.weak) {
      fs << "{";
      fs << "internalNodes" << "[:" << 0 << -1 << k.feature;
      if (haar)
        fs << static_cast<double>(k.threshold);
      else
        for (std::int32_t v : k.subset) fs << static_cast<int>(v);
      fs << "]";
      fs << "leafValues" << "[:" << static_cast<double>(k.left) << static_cast<double>(k.right) << "]";
      fs << "}";
    }
    fs << "]";
    fs << "}";
  }
  fs << "]";
  fs << "features" << "[";
  if (haar) {
    for (const auto& f : model.haar) {
      fs << "{" << "rects" << "[";
      for (int i = 0; i < f.rect_count(); ++i) {
        const auto& r = f.rects[static_cast<std::size_t>(i)];
        fs << "[:" << r.rect.x << r.rect.y << r.rect.width << r.rect.height << static_cast<double>(r.weight) << "]";
      }
      fs << "]" << "tilted" << (f.tilted ? 1 : 0) << "}";
    }
  } else {
    for (const auto& f : model.lbp)
      fs << "{" << "rect" << "[:" << f.block.x << f.block.y << f.block.width << f.block.height << "]" << "}";
  }
  fs << "]";
  fs << "}";
  return fs.releaseAndGetString();
}

void write_cascade_xml(const CascadeModel& model, const std::filesystem::path& file) {
  const std::string text = cascade_xml_string(model);
  horopter::detail::write_stream_atomically(file, [&](std::ostream& os) { os << text; });
}

namespace {

[[noreturn]] void bad(const std::string& what, const std::filesystem::path& file, const std::string& value = {}) {
  throw IoError("read_cascade_xml: " + what, file.string(), value);
}

std::vector<double> numbers(const cv::FileNode& n, const std::filesystem::path& file, const char* what) {
  if (!n.isSeq()) bad(std::string("'") + what + "' is not a sequence of numbers", file);
  std::vector<double> v;
  for (const auto& e : n) {
    if (!e.isReal() && !e.isInt()) bad(std::string("'") + what + "' holds a non-number", file);
    v.push_back(e.real());
  }
  return v;
}

/// A number of a sequence that must be an integer an int holds (a feature
/// index, a subset word, a rectangle coordinate): 1e300 or 0.5 is malformed.
int whole(double v, const std::filesystem::path& file, const char* what) {
  if (!(v == std::floor(v) && v >= std::numeric_limits<int>::lowest() && v <= std::numeric_limits<int>::max()))
    bad(std::string("'") + what + "' holds a value that is not an integer of int range", file, std::to_string(v));
  return static_cast<int>(v);
}

int integer(const cv::FileNode& n, const std::filesystem::path& file, const char* what) {
  if (!n.isInt()) bad(std::string("missing or non-integer '") + what + "'", file);
  return static_cast<int>(n);
}

}  // namespace

namespace {

CascadeModel read_storage(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) bad("the cascade file does not exist", file);
  horopter::detail::check_storage_text(file, "read_cascade_xml");  // NUL bytes crash OpenCV (docs/fuzzing.md)
  cv::FileStorage fs;
  try {
    if (!fs.open(file.string(), cv::FileStorage::READ)) bad("the file cannot be opened as an OpenCV storage", file);
  } catch (const cv::Exception& e) {
    bad("the file is not a valid OpenCV XML/YAML storage", file, e.err);
  } catch (const std::exception& e) {  // OpenCV's parsers let std::length_error out on some files
    bad("the file is not a valid OpenCV XML/YAML storage", file, e.what());
  }
  const cv::FileNode root = fs.getFirstTopLevelNode();
  if (root.empty() || !root.isMap()) bad("no cascade node", file);
  if (!root["stageType"].isString()) bad("no stageType: the old (pre-traincascade) format is not supported", file);
  if (static_cast<std::string>(root["stageType"]) != "BOOST") bad("stageType must be BOOST", file, root["stageType"]);
  CascadeModel m;
  const std::string ft = root["featureType"].isString() ? static_cast<std::string>(root["featureType"]) : "";
  if (ft == "HAAR")
    m.type = CascadeFeatureType::Haar;
  else if (ft == "LBP")
    m.type = CascadeFeatureType::Lbp;
  else
    bad("featureType must be HAAR or LBP", file, ft);
  m.window = {integer(root["width"], file, "width"), integer(root["height"], file, "height")};
  const cv::FileNode sp = root["stageParams"];
  if (sp.isMap()) {
    if (sp["minHitRate"].isReal()) m.params.min_hit_rate = sp["minHitRate"].real();
    if (sp["maxFalseAlarm"].isReal()) m.params.max_false_alarm = sp["maxFalseAlarm"].real();
    if (sp["weightTrimRate"].isReal()) m.params.weight_trim_rate = sp["weightTrimRate"].real();
    if (sp["maxWeakCount"].isInt()) m.params.max_weak_count = static_cast<int>(sp["maxWeakCount"]);
  }
  const cv::FileNode fp = root["featureParams"];
  if (!fp.isMap()) bad("no featureParams", file);
  const int ncat = integer(fp["maxCatCount"], file, "maxCatCount");
  if ((m.type == CascadeFeatureType::Lbp) != (ncat == 256)) bad("maxCatCount must be 256 for LBP and 0 for HAAR", file, std::to_string(ncat));
  if (fp["mode"].isString()) {
    const std::string mode = fp["mode"];
    m.haar_mode = mode == "ALL" ? HaarMode::All : mode == "CORE" ? HaarMode::Core : HaarMode::Basic;
  }
  const std::size_t node_len = m.type == CascadeFeatureType::Haar ? 4 : 3 + 8;
  const cv::FileNode stages = root["stages"];
  if (!stages.isSeq() || stages.size() == 0) bad("no stages", file);
  for (const auto& sn : stages) {
    CascadeStage st;
    const cv::FileNode thr = sn["stageThreshold"];
    if (!thr.isReal() && !thr.isInt()) bad("a stage without stageThreshold", file);
    st.threshold = static_cast<float>(thr.real());
    const cv::FileNode weak = sn["weakClassifiers"];
    if (!weak.isSeq() || weak.size() == 0) bad("a stage without weakClassifiers", file);
    for (const auto& wn : weak) {
      const auto nodes = numbers(wn["internalNodes"], file, "internalNodes");
      const auto leaves = numbers(wn["leafValues"], file, "leafValues");
      if (nodes.size() != node_len || leaves.size() != 2)
        bad("only stumps (one internal node, two leaves) are supported", file, std::to_string(nodes.size()) + " node values");
      if (nodes[0] != 0 || nodes[1] != -1) bad("a stump must have internalNodes '0 -1 ...'", file);
      Stump k;
      k.feature = whole(nodes[2], file, "internalNodes");
      if (m.type == CascadeFeatureType::Haar)
        k.threshold = static_cast<float>(nodes[3]);
      else
        for (std::size_t j = 0; j < 8; ++j) k.subset[j] = whole(nodes[3 + j], file, "internalNodes");
      k.left = static_cast<float>(leaves[0]);
      k.right = static_cast<float>(leaves[1]);
      st.weak.push_back(k);
    }
    m.stages.push_back(std::move(st));
  }
  const cv::FileNode feats = root["features"];
  if (!feats.isSeq() || feats.size() == 0) bad("no features", file);
  for (const auto& fn : feats) {
    if (m.type == CascadeFeatureType::Haar) {
      HaarFeature f;
      const cv::FileNode rects = fn["rects"];
      if (!rects.isSeq() || rects.size() < 2 || rects.size() > 3) bad("a Haar feature needs 2 or 3 rects", file);
      std::size_t i = 0;
      for (const auto& rn : rects) {
        const auto v = numbers(rn, file, "rects");
        if (v.size() != 5) bad("a Haar rect is 'x y width height weight'", file);
        f.rects[i++] = {cv::Rect(whole(v[0], file, "rects"), whole(v[1], file, "rects"), whole(v[2], file, "rects"), whole(v[3], file, "rects")),
                        static_cast<float>(v[4])};
      }
      if (!fn["tilted"].empty() && !fn["tilted"].isInt()) bad("'tilted' is not an integer", file);
      f.tilted = !fn["tilted"].empty() && static_cast<int>(fn["tilted"]) != 0;
      m.haar.push_back(f);
    } else {
      const auto v = numbers(fn["rect"], file, "rect");
      if (v.size() != 4) bad("an LBP feature rect is 'x y block_width block_height'", file);
      m.lbp.push_back({cv::Rect(whole(v[0], file, "rect"), whole(v[1], file, "rect"), whole(v[2], file, "rect"), whole(v[3], file, "rect"))});
    }
  }
  try {
    m.validate();
  } catch (const InvalidArgument& e) {
    bad(e.message(), file, e.value());
  }
  return m;
}

}  // namespace

CascadeModel read_cascade_xml(const std::filesystem::path& file) {
  // The nodes' accessors may throw too (cv::Exception on a node of another
  // type): every exception of OpenCV's becomes the reader's IoError.
  try {
    return read_storage(file);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    bad("the file is not a valid OpenCV XML/YAML storage", file, e.what());
  }
}

}  // namespace horopter::recognition
