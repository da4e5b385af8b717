#include "tools/needlectl/trajectory.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <spdlog/fmt/fmt.h>
#include <toml++/toml.h>

namespace needlesteer::needlectl {

namespace {

// x,y,z from one CSV line, when it holds exactly three numbers.
bool parse_point(const std::string& line, std::array<double, 3>& point) {
  std::istringstream in(line);
  char comma = 0;
  if (!(in >> point[0] >> comma) || comma != ',' || !(in >> point[1] >> comma) || comma != ',' ||
      !(in >> point[2])) {
    return false;
  }
  in >> std::ws;
  return in.eof();
}

std::vector<std::array<double, 3>> read_csv(const std::filesystem::path& file, std::istream& in) {
  std::vector<std::array<double, 3>> points;
  std::string line;
  bool first = true;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto text = line.find_first_not_of(" \t\r");
    if (text == std::string::npos || line[text] == '#') {
      continue;
    }
    std::array<double, 3> point{};
    if (parse_point(line, point)) {
      points.push_back(point);
    } else if (!first) {  // the first line may be a header
      throw std::runtime_error(fmt::format("{}:{}: \"{}\": expected x_m,y_m,z_m (three numbers)",
                                           file.string(), number, line));
    }
    first = false;
  }
  return points;
}

std::vector<std::array<double, 3>> read_toml(const std::filesystem::path& file) {
  toml::table document;
  try {
    document = toml::parse_file(file.string());
  } catch (const toml::parse_error& error) {
    throw std::runtime_error(fmt::format("{}: {}", file.string(), error.description()));
  }
  const toml::array* rows = document["trajectory"]["points_m"].as_array();
  if (rows == nullptr) {
    throw std::runtime_error(file.string() + ": no trajectory.points_m array");
  }
  std::vector<std::array<double, 3>> points;
  for (std::size_t i = 0; i < rows->size(); ++i) {
    const toml::array* row = rows->get(i)->as_array();
    std::array<double, 3> point{};
    for (std::size_t k = 0; row != nullptr && row->size() == 3 && k < 3; ++k) {
      const auto value = row->get(k)->value<double>();
      if (!value) {
        row = nullptr;
        break;
      }
      point[k] = *value;
    }
    if (row == nullptr || row->size() != 3) {
      throw std::runtime_error(fmt::format(
          "{}: trajectory.points_m[{}]: expected [x, y, z] (three numbers, m)", file.string(), i));
    }
    points.push_back(point);
  }
  return points;
}

}  // namespace

std::vector<std::array<double, 3>> read_trajectory_file(const std::filesystem::path& file) {
  if (file.extension() == ".toml") {
    return read_toml(file);
  }
  std::ifstream in(file);
  if (!in) {
    throw std::runtime_error(file.string() + ": cannot open the trajectory file");
  }
  return read_csv(file, in);
}

ipc::Status send_trajectory(Client& client, const std::vector<std::array<double, 3>>& points,
                            std::chrono::milliseconds verdict_timeout) {
  const std::uint32_t sequence = client.send_trajectory(points);
  const auto until = std::chrono::steady_clock::now() + verdict_timeout;
  while (std::chrono::steady_clock::now() < until) {
    client.status(std::chrono::milliseconds(200));
    const ipc::Status status = client.alive_status();
    if (status.trajectory_sequence_number == sequence) {
      return status;
    }
    if (status.trajectory_rejected_sequence_number == sequence) {
      throw std::runtime_error(status.trajectory_error);
    }
  }
  throw std::runtime_error(
      fmt::format("no verdict on trajectory {} within {} s", sequence,
                  std::chrono::duration_cast<std::chrono::seconds>(verdict_timeout).count()));
}

}  // namespace needlesteer::needlectl
