#include "horopter/binocular/calibration.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace horopter::binocular {

StereoRig rig_from_stereo_calibration(const cv::Mat& R_in, const cv::Mat& T_in) {
  if (R_in.empty() || T_in.empty()) throw InvalidArgument("rig_from_stereo_calibration: R or T is empty");
  if (R_in.depth() != CV_32F && R_in.depth() != CV_64F)
    throw InvalidArgument("rig_from_stereo_calibration: R must be CV_32F or CV_64F");
  if (T_in.depth() != CV_32F && T_in.depth() != CV_64F)
    throw InvalidArgument("rig_from_stereo_calibration: T must be CV_32F or CV_64F");
  cv::Mat R, T;
  R_in.convertTo(R, CV_64F);
  T_in.convertTo(T, CV_64F);
  if (R.total() == 3) {
    cv::Mat m;
    cv::Rodrigues(R.reshape(1, 3), m);
    R = m;
  }
  if (R.rows != 3 || R.cols != 3 || R.channels() != 1)
    throw InvalidArgument("rig_from_stereo_calibration: R must be 3x3 or a 3-vector");
  if (T.total() != 3 || T.channels() != 1) throw InvalidArgument("rig_from_stereo_calibration: T must have 3 elements");
  Eigen::Matrix3d Re;
  cv::cv2eigen(R, Re);
  const cv::Mat t = T.reshape(1, 3);
  const Eigen::Vector3d Te(t.at<double>(0), t.at<double>(1), t.at<double>(2));
  return StereoRig::from_calibration(Re, Te);
}

StereoRig rig_from_extrinsics_file(const std::string& path) {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw IoError("rig_from_extrinsics_file: cannot parse the file", path, e.what());
  }
  if (!fs.isOpened()) throw IoError("rig_from_extrinsics_file: cannot open the file", path);
  cv::Mat R, T;
  fs["R"] >> R;
  fs["T"] >> T;
  if (R.empty()) throw IoError("rig_from_extrinsics_file: key R missing", path, "R");
  if (T.empty()) throw IoError("rig_from_extrinsics_file: key T missing", path, "T");
  return rig_from_stereo_calibration(R, T);
}

}  // namespace horopter::binocular
