#pragma once
// The files of DDS Security (docs/SECURITY.md): a participant's identity and the domain's signed
// policy. needlesteerd reads them from [daemon.security], needlectl from its options, both by the
// one list of names below; ipc makes them Cyclone's configuration (ipc/dds_security.hpp).
#include <algorithm>
#include <array>
#include <filesystem>
#include <string_view>

namespace needlesteer::config {

/// All empty: no security. Otherwise all six are given; the revocation list stays optional.
struct DdsSecurityFiles {
  std::filesystem::path identity_ca;           ///< CA certificate that signs every identity (PEM)
  std::filesystem::path identity_certificate;  ///< the participant's certificate (PEM)
  std::filesystem::path private_key;           ///< its private key (PEM, unencrypted)
  std::filesystem::path permissions_ca;        ///< CA certificate that signs the documents (PEM)
  std::filesystem::path governance;            ///< signed governance document (S/MIME, .p7s)
  std::filesystem::path permissions;           ///< signed permissions document (S/MIME, .p7s)
  /// Optional (empty: none): identity_ca's revocation list (PEM); a peer whose certificate is in
  /// it fails the handshake.
  std::filesystem::path crl;

  /// Whether any of the six is given (a revocation list alone is no security).
  [[nodiscard]] bool enabled() const;
};

/// One of the six files security needs, by the name a scenario gives it (daemon.security.NAME)
/// and needlectl does (--NAME, with '-' for '_').
struct DdsSecurityFile {
  std::string_view name;
  std::filesystem::path DdsSecurityFiles::*path;
};

inline constexpr std::array<DdsSecurityFile, 6> kDdsSecurityFiles{{
    {"identity_ca", &DdsSecurityFiles::identity_ca},
    {"identity_certificate", &DdsSecurityFiles::identity_certificate},
    {"private_key", &DdsSecurityFiles::private_key},
    {"permissions_ca", &DdsSecurityFiles::permissions_ca},
    {"governance", &DdsSecurityFiles::governance},
    {"permissions", &DdsSecurityFiles::permissions},
}};

inline bool DdsSecurityFiles::enabled() const {
  return std::any_of(kDdsSecurityFiles.begin(), kDdsSecurityFiles.end(),
                     [this](const DdsSecurityFile& file) { return !(this->*file.path).empty(); });
}

/// The name of the first of the six files missing when some are given; "" when all or none are.
inline std::string_view first_missing(const DdsSecurityFiles& files) {
  if (!files.enabled()) {
    return {};
  }
  for (const auto& [name, path] : kDdsSecurityFiles) {
    if ((files.*path).empty()) {
      return name;
    }
  }
  return {};
}

}  // namespace needlesteer::config
