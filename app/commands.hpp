#pragma once
// Subcommands of the suffosion program; each returns the process exit code.
#include <string>

namespace suffosion::app {

int run_demo(const std::string& out_dir);
int run_scene(const std::string& scene_path, const std::string& out_dir);
int print_units(const std::string& scene_path, bool raise_speed);
int verify_lbm(bool long_form);
int verify_dem(bool long_form);

}  // namespace suffosion::app
