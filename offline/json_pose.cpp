#include "offline/json_pose.hpp"

namespace needlesteer::offline {

nlohmann::json to_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json pose_to_json(const Eigen::Isometry3d& X) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) {
    rows.push_back(to_json(X.linear().row(r).transpose()));
  }
  return {{"position_m", to_json(X.translation())}, {"rotation", rows}};
}

nlohmann::json joints_to_json(const Eigen::Matrix<double, 6, 1>& q) {
  nlohmann::json values = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) {
    values.push_back(q[i]);
  }
  return values;
}

}  // namespace needlesteer::offline
