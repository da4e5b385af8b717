#pragma once
// `needlectl trajectory FILE`: the path to follow, sent over DDS, and the daemon's verdict: the
// daemon validates it as a scenario's [trajectory] (inside the gel, clear of obstacles, a start
// pose the robot reaches) and builds the insertion for it, or refuses it with the reason.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "tools/needlectl/client.hpp"

namespace needlesteer::needlectl {

/// Waypoints from a file: CSV "x_m,y_m,z_m" lines in the gel rest frame G (a header line and
/// '#' comments allowed), or a TOML file's trajectory.points_m (a scenario file). Throws
/// std::runtime_error naming the file, the line and what is wrong.
std::vector<std::array<double, 3>> read_trajectory_file(const std::filesystem::path& file);

/// Sends the points and waits up to `verdict_timeout` for the daemon to accept them (its status
/// shows the sequence number in use) or refuse them (throws std::runtime_error with the reason).
/// Returns the accepted status.
ipc::Status send_trajectory(Client& client, const std::vector<std::array<double, 3>>& points,
                            std::chrono::milliseconds verdict_timeout);

}  // namespace needlesteer::needlectl
