#pragma once
// DDS Security (OMG DDS Security 1.1) with Cyclone DDS's builtin plugins, which Debian's libddsc
// ships: authentication (PKI-DH: X.509 identities of one identity CA), access control (a
// governance document and a permissions document, S/MIME-signed by the permissions CA) and
// cryptography (AES-GCM). The settings become a Cyclone XML fragment that is appended to a
// program's DDS configuration, so every other setting (interfaces, peers) stays where it is.
// docs/SECURITY.md says what is protected and how to make the files.
#include <filesystem>
#include <string>

#include "config/dds_security_files.hpp"

namespace needlesteer::ipc {

/// The files of one participant's identity and of the domain's policy (relative paths from the
/// working directory). All empty: no security.
using SecurityFiles = config::DdsSecurityFiles;

/// The files of identity `name` in a folder laid out as scripts/make-test-pki writes one: ca.pem
/// (the identity CA and the permissions CA), NAME.pem and NAME_key.pem, governance.p7s,
/// permissions.p7s, and crl.pem when the folder has one. Whether the others exist is the caller's
/// to check.
SecurityFiles pki_folder_files(const std::filesystem::path& folder, const std::string& name);

/// The Cyclone configuration fragment (Domain/Security with the three plugins, file: URIs of the
/// absolute paths) for files.enabled(); "" otherwise.
std::string security_config(const SecurityFiles& files);

/// config ("" for Cyclone's default, XML text or file URIs) with the security fragment after it,
/// comma-separated as in CYCLONEDDS_URI; config itself when security is off.
std::string with_security(const std::string& config, const SecurityFiles& files);

/// What Cyclone 0.10 does not check when it creates the participant (it fails only later, in the
/// handshake with each peer): that the private key is the certificate's and that the identity CA
/// signed the certificate (within its validity, not in the crl when one is given). Empty when
/// they hold; else the problem, naming the files.
std::string identity_problem(const SecurityFiles& files);

}  // namespace needlesteer::ipc
