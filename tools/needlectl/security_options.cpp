#include "tools/needlectl/security_options.hpp"

#include <filesystem>
#include <utility>
#include <vector>

namespace needlesteer::needlectl {

void add_security_options(CLI::App& app, SecurityOptions& options) {
  const char* const group = "DDS Security (docs/SECURITY.md)";
  app.add_option("--security", options.folder,
                 "Folder with ca.pem, governance.p7s, permissions.p7s and the identity "
                 "(scripts/make-test-pki's layout)")
      ->group(group);
  app.add_option("--identity", options.identity,
                 "Identity in the --security folder: NAME.pem and NAME_key.pem")
      ->capture_default_str()
      ->group(group);
  ipc::SecurityFiles& f = options.files;
  const std::vector<std::pair<const char*, std::string*>> files{
      {"--identity-ca", &f.identity_ca},
      {"--identity-certificate", &f.identity_certificate},
      {"--private-key", &f.private_key},
      {"--permissions-ca", &f.permissions_ca},
      {"--governance", &f.governance},
      {"--permissions", &f.permissions},
      {"--crl", &f.crl}};
  for (const auto& [name, value] : files) {
    app.add_option(name, *value, "DDS Security file (over the --security folder's)")
        ->check(CLI::ExistingFile)
        ->group(group);
  }
}

namespace {

// The folder's file for `name` unless one was given on its own.
std::string from_folder(const SecurityOptions& options, const std::string& given,
                        const std::string& name) {
  if (!given.empty() || options.folder.empty()) {
    return given;
  }
  const std::filesystem::path file = std::filesystem::path(options.folder) / name;
  if (!std::filesystem::is_regular_file(file)) {
    throw CLI::ValidationError("--security", "no such file: " + file.string() +
                                                 " (the folder needs ca.pem, governance.p7s, "
                                                 "permissions.p7s, NAME.pem and NAME_key.pem)");
  }
  return file.string();
}

// The folder's revocation list when it has one (peers with a revoked certificate are refused).
std::string optional_from_folder(const SecurityOptions& options, const std::string& given,
                                 const std::string& name) {
  if (!given.empty() || options.folder.empty()) {
    return given;
  }
  const std::filesystem::path file = std::filesystem::path(options.folder) / name;
  return std::filesystem::is_regular_file(file) ? file.string() : std::string();
}

}  // namespace

ipc::SecurityFiles security_files(const SecurityOptions& options) {
  const ipc::SecurityFiles& f = options.files;
  ipc::SecurityFiles files{
      .identity_ca = from_folder(options, f.identity_ca, "ca.pem"),
      .identity_certificate =
          from_folder(options, f.identity_certificate, options.identity + ".pem"),
      .private_key = from_folder(options, f.private_key, options.identity + "_key.pem"),
      .permissions_ca = from_folder(options, f.permissions_ca, "ca.pem"),
      .governance = from_folder(options, f.governance, "governance.p7s"),
      .permissions = from_folder(options, f.permissions, "permissions.p7s"),
      .crl = optional_from_folder(options, f.crl, "crl.pem")};
  if (!files.enabled()) {
    return files;
  }
  for (const std::string* file :
       {&files.identity_ca, &files.identity_certificate, &files.private_key, &files.permissions_ca,
        &files.governance, &files.permissions}) {
    if (file->empty()) {
      throw CLI::ValidationError("DDS Security",
                                 "give --security DIR or all six of --identity-ca, "
                                 "--identity-certificate, --private-key, --permissions-ca, "
                                 "--governance and --permissions");
    }
  }
  if (const std::string problem = ipc::identity_problem(files); !problem.empty()) {
    throw CLI::ValidationError("DDS Security", problem);
  }
  return files;
}

}  // namespace needlesteer::needlectl
