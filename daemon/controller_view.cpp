#include "daemon/controller_view.hpp"

namespace needlesteer::daemon {

void take_view(const runtime::InsertionSession& session, const Eigen::Vector3d& p_WTarget,
               const ipc::Time& stamp, std::uint32_t sequence_number, ControllerView& view) {
  const fem::InsertionData& data = session.data();
  view.stamp = stamp;
  view.sequence_number = sequence_number;
  // The same product as the cycle's p_WTip (InsertionSession::measure): the drawn tip is the
  // TipError's to the bit.
  view.X_WM = data.X_MW.inverse();
  const auto& nodes = data.needle.nodes;
  view.needle_node_count =
      static_cast<int>(std::min<std::size_t>(nodes.size(), view.p_WNeedle.size()));
  for (int i = 0; i < view.needle_node_count; ++i) {
    view.p_WNeedle[static_cast<std::size_t>(i)] = view.X_WM * nodes[static_cast<std::size_t>(i)].x;
  }
  const fem::EmbeddedPath& path = session.path();
  const std::size_t count = path.vertex_count();
  const std::size_t stride = (count + view.p_WPath.size() - 1) / view.p_WPath.size();
  std::size_t drawn = 0;
  for (std::size_t i = 0; i < count; i += stride) {
    view.p_WPath[drawn++] = view.X_WM * path.vertex(i, data.x_gel);
  }
  if (count > 0 && (count - 1) % stride != 0) {  // the end, which the stride stepped over
    view.p_WPath[drawn == view.p_WPath.size() ? drawn - 1 : drawn++] =
        view.X_WM * path.vertex(count - 1, data.x_gel);
  }
  view.path_point_count = static_cast<int>(drawn);
  view.p_WTarget = p_WTarget;
}

}  // namespace needlesteer::daemon
