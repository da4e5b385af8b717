// Loads the built-in default scenario with an override, as needlesteer's programs do, and names a
// topic of the daemon with its DDS type: what a C++ user of the installed package starts from.
#include <iostream>

#include "config/scenario_loader.hpp"
#include "ipc/topics.hpp"

int main() {
  const needlesteer::config::Scenario scenario =
      needlesteer::config::load_scenario(std::nullopt, {"gel.target_nodes=600"});
  using Status = needlesteer::ipc::Topic<needlesteer::ipc::Status>;
  std::cout << "gel nodes " << scenario.gel.target_nodes << ", "
            << scenario.trajectory.points_G_m.size() << " waypoints; topic " << Status::name
            << " of type " << Status::descriptor->m_typename << '\n';
  return 0;
}
