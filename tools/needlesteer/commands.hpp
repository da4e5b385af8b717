#pragma once
#include <CLI/CLI.hpp>

#include "app/run_cli.hpp"

namespace needlesteer::tools {

/// `needlesteer kinematics [SCENARIO] [--set k=v]... --q-deg a,b,c,d,e,f | --q-rad ...`
app::Command add_kinematics_command(CLI::App& app);

/// `needlesteer urdf [SCENARIO] [--set k=v]...`
app::Command add_urdf_command(CLI::App& app);

/// `needlesteer start-pose [SCENARIO] [--set k=v]... [--json]`
app::Command add_start_pose_command(CLI::App& app);

/// `needlesteer equilibrium [SCENARIO] [--set k=v]... [--out DIR] [--vtk]`
app::Command add_equilibrium_command(CLI::App& app);

/// `needlesteer run [SCENARIO] [--set k=v]... [--controller inverse|rigid|replay] [--joints
/// FILE.csv]
/// [--out DIR] [--vtk]`
app::Command add_run_command(CLI::App& app);

/// `needlesteer sweep [SCENARIO] [--set k=v]... --param KEY --values a,b,c [--controller ...]
/// [--out DIR]`
app::Command add_sweep_command(CLI::App& app);

/// `needlesteer bench [SCENARIO] [--set k=v]... [--nodes LIST] [--mode async,sync] [--steps N]
/// [--out DIR]`
app::Command add_bench_command(CLI::App& app);

/// `needlesteer plant [SCENARIO] [--set k=v]... [--summary FILE.json]`
app::Command add_plant_command(CLI::App& app);

}  // namespace needlesteer::tools
