// Cost of the mechanics core: gel assembly, CHOLMOD factorisation and solves at the paper's mesh
// sizes and beyond, and the needle's tangent and block-tridiagonal solve.
// Run: build/bench/mechanics_bench [max_nodes]   (Release build; OPENBLAS_NUM_THREADS as you wish)
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/timing.hpp"
#include "fem/gel/gel_model.hpp"
#include "fem/mesh/box_mesh.hpp"
#include "fem/needle/beam_autodiff.hpp"
#include "fem/needle/needle_statics.hpp"

namespace {

using namespace needlesteer;

void gel_row(int target_nodes) {
  const Eigen::Vector3d size(0.08, 0.06, 0.10);
  const std::vector<fem::DirichletBox> bottom{
      {Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1e-9), Eigen::Vector3d(1, 1, 1e-9)),
       {true, true, true}}};
  const fem::GelModel model = fem::make_gel_model(
      fem::make_box_mesh(size, fem::choose_box_resolution(size, target_nodes)), 20e3, 0.45, bottom);
  const fem::GelAssembly assembly(model);
  fem::SymmetricLower K = assembly.pattern();
  Eigen::VectorXd f_int(model.dof_count());
  Eigen::Matrix3Xd x = model.mesh.rest_positions_G_m;
  x.row(2) *= 0.99;
  const int repeats = target_nodes > 5000 ? 5 : 11;
  const double force_ms =
      1e-6 * bench::median_ns_per_call([&] { fem::GelAssembly::internal_forces(model, x, f_int); },
                                       repeats, 1);
  const double assemble_ms =
      1e-6 *
      bench::median_ns_per_call(
          [&] { assembly.assemble(model, x, fem::Tangent::consistent, K, f_int); }, repeats, 1);
  const double assemble_eq1_ms =
      1e-6 *
      bench::median_ns_per_call(
          [&] { assembly.assemble(model, x, fem::Tangent::corotated, K, f_int); }, repeats, 1);
  fem::SparseCholesky cholesky;
  const double analyze_ms = 1e-6 * bench::median_ns_per_call([&] { cholesky.analyze(K); }, 1, 1);
  const double factor_ms =
      1e-6 * bench::median_ns_per_call([&] { (void)cholesky.factorize(K); }, repeats, 1);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(model.free_count);
  Eigen::VectorXd x1;
  const double solve1_ms =
      1e-6 * bench::median_ns_per_call([&] { cholesky.solve(b, x1); }, repeats, 3);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Ones(model.free_count, 40);
  Eigen::MatrixXd X;
  const double solve40_ms =
      1e-6 * bench::median_ns_per_call([&] { cholesky.solve(B, X); }, repeats, 1);
  std::printf("| %d | %d | %zu | %.2f | %.2f | %.2f | %.1f | %.1f | %.2fM | %.2f | %.1f |\n",
              model.mesh.node_count(), model.free_count, model.mesh.tet_count(), force_ms,
              assemble_ms, assemble_eq1_ms, analyze_ms, factor_ms,
              cholesky.factor_nonzeros() * 1e-6, solve1_ms, solve40_ms);
}

void needle_row(int elements) {
  const fem::NeedleModel model = fem::make_needle_model(
      0.12, fem::BeamSection::circular_tube(0.000454, 0.0003015, 200e9, 0.29), elements,
      Eigen::Isometry3d::Identity());
  fem::NeedleState state = fem::rest_state(model);
  for (std::size_t i = 0; i < state.nodes.size(); ++i) {
    state.nodes[i].x.x() += 1e-4 * static_cast<double>(i * i);  // a bent needle
  }
  fem::BlockTridiagonal K(model.node_count() - 1);
  Eigen::VectorXd g;
  const double force_us =
      1e-3 *
      bench::median_ns_per_call([&] { g = fem::needle_internal_forces(model, state); }, 11, 10);
  const double tangent_us =
      1e-3 *
      bench::median_ns_per_call([&] { fem::assemble_needle_tangent(model, state, K, g); }, 11, 10);
  Eigen::VectorXd r = Eigen::VectorXd::Ones(6 * (model.node_count() - 1));
  const double solve_us = 1e-3 * bench::median_ns_per_call(
                                     [&] {
                                       fem::assemble_needle_tangent(model, state, K, g);
                                       (void)K.factorize();
                                       K.solve(r);
                                     },
                                     11, 10) -
                          tangent_us;
  // The same elements' tangents by automatic differentiation (the closed form's reference).
  fem::BeamVector g_e;
  fem::BeamMatrix K_e;
  const double autodiff_us = 1e-3 * bench::median_ns_per_call(
                                        [&] {
                                          for (std::size_t e = 0; e < model.elements.size(); ++e) {
                                            fem::beam_element_tangent_autodiff(
                                                model.section, model.elements[e], state.nodes[e],
                                                state.nodes[e + 1], g_e, K_e);
                                          }
                                        },
                                        11, 10);
  std::printf("| %d | %.1f | %.1f | %.1f | %.1f |\n", elements, force_us, tangent_us, autodiff_us,
              solve_us);
}

}  // namespace

int main(int argc, char** argv) {
  const int max_nodes = argc > 1 ? std::atoi(argv[1]) : 20000;
  const char* threads = std::getenv("OPENBLAS_NUM_THREADS");
  std::printf("machine: %s; OPENBLAS_NUM_THREADS=%s\n\n", bench::machine_description().c_str(),
              threads != nullptr ? threads : "(unset)");
  std::printf("Gel, 80 x 60 x 100 mm box, bottom fixed, medians (ms)\n\n");
  std::printf(
      "| nodes | free dofs | tets | force pass | assemble (consistent) | assemble (eq. 1) "
      "| analyse (once) | factorise | nnz(L) | solve 1 rhs | solve 40 rhs |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const int nodes : {600, 1100, 1500, 1800, 5000, 10000, 20000}) {
    if (nodes <= max_nodes) {
      gel_row(nodes);
    }
  }
  std::printf(
      "\nNeedle, medians (us)\n\n| elements | internal forces | tangent + forces | "
      "element tangents by autodiff | copy + block LU factorise + solve "
      "|\n|---|---|---|---|---|\n");
  for (const int elements : {24, 48}) {
    needle_row(elements);
  }
  return 0;
}
