#pragma once
// A scenario file written into a fresh temporary folder for one test, removed afterwards.
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <string_view>

namespace needlesteer::testing {

class ScenarioFile {
 public:
  explicit ScenarioFile(std::string_view text, std::string_view name = "scenario.toml") {
    std::random_device entropy;
    dir_ = std::filesystem::temp_directory_path() /
           ("needlesteer-test-" + std::to_string(entropy()) + std::to_string(entropy()));
    std::filesystem::create_directories(dir_);
    path_ = dir_ / name;
    std::ofstream(path_) << text;
  }
  ~ScenarioFile() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  ScenarioFile(const ScenarioFile&) = delete;
  ScenarioFile& operator=(const ScenarioFile&) = delete;
  ScenarioFile(ScenarioFile&&) = delete;
  ScenarioFile& operator=(ScenarioFile&&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::filesystem::path path_;
};

}  // namespace needlesteer::testing
