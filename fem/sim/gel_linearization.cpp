#include "fem/sim/gel_linearization.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "fem/mesh/spatial_queries.hpp"

namespace needlesteer::fem {

namespace {

// The points ahead of the tip the worker computes columns for (besides the tip's own) are at most
// this far apart over the request's lead: a new anchor or the tip's contact borrows from one at
// most half this far away while the tip stays within the lead.
constexpr double kAheadSpacing_m = 0.5e-3;
// The most points ahead (a longer lead spaces them further apart).
constexpr int kMostPointsAhead = 8;

// The largest number of anchors the shaft can hold (one per anchor spacing along the needle),
// with room for the constraints of a step that adds one.
std::size_t point_capacity(const InsertionModel& model) {
  const double spacing_m = std::max(model.interaction.anchor_spacing_m, 1e-4);
  return static_cast<std::size_t>(model.needle.length_m / spacing_m) + 8 + kMaxMarkers;
}

Eigen::Vector3d rest_position(const InsertionModel& model, const PointWeights& point) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < point.count; ++k) {
    p += point.weights[static_cast<std::size_t>(k)] *
         model.gel_rest_W.col(point.nodes[static_cast<std::size_t>(k)]);
  }
  return p;
}

// The point of the linearisation nearest to a rest position, and its distance.
std::pair<std::size_t, double> nearest_point(const GelLinearization& linearization,
                                             const Eigen::Vector3d& p_rest) {
  std::pair<std::size_t, double> best{0, std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < linearization.points_rest_W.size(); ++i) {
    const double d = (linearization.points_rest_W[i] - p_rest).norm();
    if (d < best.second) {
      best = {i, d};
    }
  }
  return best;
}

// B_p^T scattered over the free dofs: 3 columns (x, y, z) at column `first`.
void scatter_point(const InsertionModel& model, const Anchor& point, Eigen::MatrixXd& rhs,
                   Eigen::Index first) {
  const Tet& tet = model.gel.mesh.tets[point.tet];
  for (int k = 0; k < 4; ++k) {
    for (int c = 0; c < 3; ++c) {
      const int f =
          model.gel.free_index[3 * static_cast<std::size_t>(tet[k]) + static_cast<std::size_t>(c)];
      if (f >= 0) {
        rhs(f, first + c) += point.barycentric[k];
      }
    }
  }
}

// The entry point (on the surface at rest) as a material point, when the rest mesh holds it.
std::optional<Anchor> entry_point(const InsertionModel& model) {
  const auto at = TetLocator(model.gel.mesh, model.gel_rest_W).locate(model.p_WEntry, 1e-6);
  if (!at) {
    return std::nullopt;
  }
  return Anchor{-1, at->tet, at->barycentric};
}

}  // namespace

LinearizationRequest::LinearizationRequest(const InsertionModel& model)
    : x_gel(model.gel_rest_W),
      max_points(point_capacity(model)),
      lead_m(model.interaction.anchor_spacing_m) {
  points.reserve(max_points);
}

void fill_request(const InsertionModel& model, const InsertionData& data, double time_s,
                  LinearizationRequest& request) {
  request.step = data.steps;
  request.time_s = time_s;
  request.x_gel = data.x_gel;
  request.points.clear();
  for (const Anchor& anchor : data.anchors) {
    if (request.points.size() < request.max_points) {
      request.points.push_back(anchor);
    }
  }
  if (data.contact && request.points.size() < request.max_points) {
    request.points.push_back(contact_anchor(model, *data.contact, -1));
  }
  // The registered markers' material points (their rows' compliance, closed loop).
  for (int i = 0; i < data.registration.marker_count; ++i) {
    if (request.points.size() < request.max_points) {
      request.points.push_back(data.registration.markers[static_cast<std::size_t>(i)]);
    }
  }
  request.p_WTip = data.needle.tip();
  request.u_WTip = data.needle.nodes.back().R * model.needle.elements.back().R0.col(0);
}

GelLinearizer::GelLinearizer(const InsertionModel& model)
    : tangent_(model.gel), entry_(entry_point(model)) {}

void GelLinearizer::compute(const InsertionModel& model, const LinearizationRequest& request,
                            GelLinearization& out) {
  const auto start = std::chrono::steady_clock::now();
  out.version = ++version_;
  out.source_step = request.step;
  out.source_time_s = request.time_s;
  out.p_WTip = request.p_WTip;
  out.ok = true;
  if (!tangent_.linearize(model.gel, request.x_gel, model.options.gel_tangent, dx_free_,
                          out.fault)) {
    out.ok = false;
    return;
  }
  out.x_free.resize(model.gel.free_count);
  for (std::size_t dof = 0; dof < model.gel.free_index.size(); ++dof) {
    const int k = model.gel.free_index[dof];
    if (k >= 0) {
      out.x_free[k] = request.x_gel.reshaped()[static_cast<Eigen::Index>(dof)] + dx_free_[k];
    }
  }
  out.points = request.points;
  if (entry_) {
    out.points.push_back(*entry_);
  }
  // Where the next anchors and the tip's contact will be before a newer linearisation is in use:
  // the material points at the tip and ahead of it over the lead.
  const TetLocator locator(model.gel.mesh, request.x_gel);
  const double lead_m = std::max(request.lead_m, kAheadSpacing_m);
  const int ahead =
      std::min(static_cast<int>(std::ceil(lead_m / kAheadSpacing_m)), kMostPointsAhead);
  for (int k = 0; k <= ahead; ++k) {
    const double ahead_m = lead_m * k / ahead;
    if (const auto at = locator.locate(request.p_WTip + ahead_m * request.u_WTip)) {
      out.points.push_back({-1, at->tet, at->barycentric});
    }
  }
  out.points_rest_W.clear();
  const auto count = static_cast<Eigen::Index>(out.points.size());
  rhs_.setZero(model.gel.free_count, 3 * count);
  for (Eigen::Index i = 0; i < count; ++i) {
    const Anchor& point = out.points[static_cast<std::size_t>(i)];
    out.points_rest_W.push_back(anchor_position(model.gel.mesh, model.gel_rest_W, point));
    scatter_point(model, point, rhs_, 3 * i);
  }
  tangent_.factor.solve(rhs_, out.columns);
  out.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void gel_free_motion_from(const InsertionModel& model, const GelLinearization& linearization,
                          const Eigen::Matrix3Xd& x_gel, Eigen::VectorXd& dx_gel_free) {
  dx_gel_free.resize(model.gel.free_count);
  for (std::size_t dof = 0; dof < model.gel.free_index.size(); ++dof) {
    const int k = model.gel.free_index[dof];
    if (k >= 0) {
      dx_gel_free[k] = linearization.x_free[k] - x_gel.reshaped()[static_cast<Eigen::Index>(dof)];
    }
  }
}

double gel_compliance_from(const InsertionModel& model, const GelLinearization& linearization,
                           const ConstraintRows& rows, GelRowColumns& columns,
                           ConstraintMatrix& W_gel) {
  const Eigen::Index m = rows.rows();
  columns.rows = static_cast<int>(m);
  double proxy_m = 0.0;
  const std::vector<RowGelPoint>& gel_points = rows.gel_points();
  for (Eigen::Index r = 0; r < m; ++r) {
    const auto j = static_cast<std::size_t>(r);
    columns.point[j] = -1;
    if (j < gel_points.size() && gel_points[j].point.count > 0) {
      const auto [point, distance_m] =
          nearest_point(linearization, rest_position(model, gel_points[j].point));
      proxy_m = std::max(proxy_m, distance_m);
      columns.point[j] = static_cast<int>(point);
      columns.direction[j] = gel_points[j].direction;
    }
  }
  // W(i, j) = sum over the nonzeros (i, k) of H of H(i, k) X(k, j); then exactly symmetric.
  const ConstraintJacobianView H = rows.H_gel();
  W_gel.setZero(m, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (ConstraintJacobianView::InnerIterator it(H, i); it; ++it) {
      const int f = model.gel.free_index[static_cast<std::size_t>(it.col())];
      if (f < 0) {
        continue;
      }
      for (Eigen::Index j = 0; j < m; ++j) {
        const int p = columns.point[static_cast<std::size_t>(j)];
        if (p >= 0) {
          W_gel(i, j) -= it.value() * linearization.columns.row(f).segment<3>(3 * p).dot(
                                          columns.direction[static_cast<std::size_t>(j)]);
        }
      }
    }
  }
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index i = j + 1; i < m; ++i) {
      W_gel(i, j) = W_gel(j, i) = 0.5 * (W_gel(i, j) + W_gel(j, i));
    }
  }
  return proxy_m;
}

}  // namespace needlesteer::fem
