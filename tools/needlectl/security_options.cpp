#include "tools/needlectl/security_options.hpp"

#include <algorithm>
#include <filesystem>
#include <string_view>

namespace needlesteer::needlectl {

namespace {

constexpr const char* kGroup = "DDS Security (docs/SECURITY.md)";

// A file's option: --NAME, with '-' for the '_' of its name in config::kDdsSecurityFiles.
void add_file_option(CLI::App& app, std::string_view name, std::filesystem::path& file) {
  std::string option = "--" + std::string(name);
  std::replace(option.begin(), option.end(), '_', '-');
  app.add_option(option, file, "DDS Security file (over the --security folder's)")
      ->check(CLI::ExistingFile)
      ->group(kGroup);
}

}  // namespace

void add_security_options(CLI::App& app, SecurityOptions& options) {
  app.add_option("--security", options.folder,
                 "Folder with ca.pem, governance.p7s, permissions.p7s and the identity "
                 "(scripts/make-test-pki's layout)")
      ->group(kGroup);
  app.add_option("--identity", options.identity,
                 "Identity in the --security folder: NAME.pem and NAME_key.pem")
      ->capture_default_str()
      ->group(kGroup);
  for (const auto& [name, path] : config::kDdsSecurityFiles) {
    add_file_option(app, name, options.files.*path);
  }
  add_file_option(app, "crl", options.files.crl);
}

namespace {

// The files not given on their own taken from the folder: each of the six must be there, its
// revocation list is used when it has one.
void take_from_folder(const SecurityOptions& options, ipc::SecurityFiles& files) {
  const ipc::SecurityFiles in_folder = ipc::pki_folder_files(options.folder, options.identity);
  for (const auto& [name, path] : config::kDdsSecurityFiles) {
    if (!(files.*path).empty()) {
      continue;
    }
    if (!std::filesystem::is_regular_file(in_folder.*path)) {
      throw CLI::ValidationError("--security", "no such file: " + (in_folder.*path).string() +
                                                   " (the folder needs ca.pem, governance.p7s, "
                                                   "permissions.p7s, NAME.pem and NAME_key.pem)");
    }
    files.*path = in_folder.*path;
  }
  if (files.crl.empty()) {
    files.crl = in_folder.crl;
  }
}

}  // namespace

ipc::SecurityFiles security_files(const SecurityOptions& options) {
  ipc::SecurityFiles files = options.files;
  if (!options.folder.empty()) {
    take_from_folder(options, files);
  }
  if (!files.enabled()) {
    return files;
  }
  if (!config::first_missing(files).empty()) {
    throw CLI::ValidationError("DDS Security",
                               "give --security DIR or all six of --identity-ca, "
                               "--identity-certificate, --private-key, --permissions-ca, "
                               "--governance and --permissions");
  }
  if (const std::string problem = ipc::identity_problem(files); !problem.empty()) {
    throw CLI::ValidationError("DDS Security", problem);
  }
  return files;
}

}  // namespace needlesteer::needlectl
