#pragma once
// needlectl's DDS Security options (docs/SECURITY.md): a folder laid out as scripts/make-test-pki
// writes it (its crl.pem used when there is one) and the identity to use in it, or each file on
// its own (a deployment whose identity CA and permissions CA differ). Parent options: accepted
// before and after the subcommand.
#include <string>

#include <CLI/CLI.hpp>

#include "ipc/dds_security.hpp"

namespace needlesteer::needlectl {

struct SecurityOptions {
  std::string folder;               ///< --security DIR
  std::string identity = "client";  ///< --identity NAME: DIR/NAME.pem and DIR/NAME_key.pem
  ipc::SecurityFiles files;         ///< the files given one by one (over the folder's)
};

void add_security_options(CLI::App& app, SecurityOptions& options);

/// The files to use (all empty: no security). Throws CLI::ValidationError (exit status 2) naming
/// the option and the file when one is missing, when only some are given, or when the private key
/// is not the certificate's or the identity CA did not sign it.
ipc::SecurityFiles security_files(const SecurityOptions& options);

}  // namespace needlesteer::needlectl
