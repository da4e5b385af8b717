#pragma once
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace needlesteer::offline {

nlohmann::json to_json(const Eigen::Vector3d& v);
/// {"position_m": [x, y, z], "rotation": [[r00, r01, r02], [..], [..]]} (rows of the matrix).
nlohmann::json pose_to_json(const Eigen::Isometry3d& X);
nlohmann::json joints_to_json(const Eigen::Matrix<double, 6, 1>& q);

}  // namespace needlesteer::offline
