#include "ipc/dds_security.hpp"

#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <cstdio>
#include <filesystem>
#include <memory>

namespace needlesteer::ipc {

SecurityFiles pki_folder_files(const std::filesystem::path& folder, const std::string& name) {
  const std::filesystem::path crl = folder / "crl.pem";
  return {.identity_ca = folder / "ca.pem",
          .identity_certificate = folder / (name + ".pem"),
          .private_key = folder / (name + "_key.pem"),
          .permissions_ca = folder / "ca.pem",
          .governance = folder / "governance.p7s",
          .permissions = folder / "permissions.p7s",
          .crl = std::filesystem::is_regular_file(crl) ? crl : std::filesystem::path()};
}

namespace {

// The path as Cyclone's security plugins want it ("file:" and the absolute path), escaped for XML.
std::string file_uri(const std::filesystem::path& path) {
  std::string uri = "file:";
  for (const char c : std::filesystem::absolute(path).string()) {
    switch (c) {
      case '&':
        uri += "&amp;";
        break;
      case '<':
        uri += "&lt;";
        break;
      case '>':
        uri += "&gt;";
        break;
      default:
        uri += c;
    }
  }
  return uri;
}

std::string element(const char* name, const std::filesystem::path& path) {
  return std::string("<") + name + ">" + file_uri(path) + "</" + name + ">";
}

}  // namespace

// The plugins are named as Cyclone's defaults (dds_security_auth, _ac, _crypto): Debian's libddsc
// looks them up in its own folder (/usr/lib/<arch>/libddsc0debian), not on the library path.
std::string security_config(const SecurityFiles& files) {
  if (!files.enabled()) {
    return {};
  }
  return "<CycloneDDS><Domain id=\"any\"><Security>"
         "<Authentication>" +
         element("IdentityCA", files.identity_ca) +
         element("IdentityCertificate", files.identity_certificate) +
         element("PrivateKey", files.private_key) +
         (files.crl.empty() ? std::string() : element("CRL", files.crl)) +
         "</Authentication>"
         "<AccessControl>" +
         element("PermissionsCA", files.permissions_ca) + element("Governance", files.governance) +
         element("Permissions", files.permissions) +
         "</AccessControl>"
         "<Cryptographic/>"
         "</Security></Domain></CycloneDDS>";
}

std::string with_security(const std::string& config, const SecurityFiles& files) {
  if (!files.enabled()) {
    return config;
  }
  return config.empty() ? security_config(files) : config + "," + security_config(files);
}

namespace {

using X509Ptr = std::unique_ptr<X509, decltype(&X509_free)>;
using KeyPtr = std::unique_ptr<EVP_PKEY, decltype(&EVP_PKEY_free)>;

X509Ptr read_certificate(const std::filesystem::path& path) {
  const std::unique_ptr<FILE, decltype(&std::fclose)> file(std::fopen(path.c_str(), "r"),
                                                           &std::fclose);
  return {file ? PEM_read_X509(file.get(), nullptr, nullptr, nullptr) : nullptr, &X509_free};
}

using CrlPtr = std::unique_ptr<X509_CRL, decltype(&X509_CRL_free)>;

CrlPtr read_crl(const std::filesystem::path& path) {
  const std::unique_ptr<FILE, decltype(&std::fclose)> file(std::fopen(path.c_str(), "r"),
                                                           &std::fclose);
  return {file ? PEM_read_X509_CRL(file.get(), nullptr, nullptr, nullptr) : nullptr,
          &X509_CRL_free};
}

KeyPtr read_key(const std::filesystem::path& path) {
  const std::unique_ptr<FILE, decltype(&std::fclose)> file(std::fopen(path.c_str(), "r"),
                                                           &std::fclose);
  return {file ? PEM_read_PrivateKey(file.get(), nullptr, nullptr, nullptr) : nullptr,
          &EVP_PKEY_free};
}

// Empty when ca signed certificate, it is valid today and not in crl (when not null); else
// OpenSSL's reason.
std::string verification_problem(X509* ca, X509* certificate, X509_CRL* crl) {
  const std::unique_ptr<X509_STORE, decltype(&X509_STORE_free)> store(X509_STORE_new(),
                                                                      &X509_STORE_free);
  const std::unique_ptr<X509_STORE_CTX, decltype(&X509_STORE_CTX_free)> context(
      X509_STORE_CTX_new(), &X509_STORE_CTX_free);
  if (!store || !context || X509_STORE_add_cert(store.get(), ca) != 1 ||
      (crl != nullptr && (X509_STORE_add_crl(store.get(), crl) != 1 ||
                          X509_STORE_set_flags(store.get(), X509_V_FLAG_CRL_CHECK) != 1)) ||
      X509_STORE_CTX_init(context.get(), store.get(), certificate, nullptr) != 1) {
    return "could not be checked (OpenSSL)";
  }
  if (X509_verify_cert(context.get()) == 1) {
    return {};
  }
  return X509_verify_cert_error_string(X509_STORE_CTX_get_error(context.get()));
}

}  // namespace

std::string identity_problem(const SecurityFiles& files) {
  // What these checks leave in OpenSSL's error queue would be reported by Cyclone's plugins (the
  // same library, the same thread) as the reason of their own next failure.
  struct ClearErrors {
    ClearErrors() = default;
    ClearErrors(const ClearErrors&) = delete;
    ClearErrors& operator=(const ClearErrors&) = delete;
    ~ClearErrors() { ERR_clear_error(); }
  } const clear_errors;
  const X509Ptr certificate = read_certificate(files.identity_certificate);
  if (!certificate) {
    return "identity_certificate " + files.identity_certificate.string() + " is no PEM certificate";
  }
  const X509Ptr ca = read_certificate(files.identity_ca);
  if (!ca) {
    return "identity_ca " + files.identity_ca.string() + " is no PEM certificate";
  }
  const KeyPtr key = read_key(files.private_key);
  if (!key) {
    return "private_key " + files.private_key.string() + " is no unencrypted PEM private key";
  }
  if (X509_check_private_key(certificate.get(), key.get()) != 1) {
    return "private_key " + files.private_key.string() +
           " is not the key of identity_certificate " + files.identity_certificate.string();
  }
  const CrlPtr crl = files.crl.empty() ? CrlPtr(nullptr, &X509_CRL_free) : read_crl(files.crl);
  if (!files.crl.empty() && !crl) {
    return "crl " + files.crl.string() + " is no PEM revocation list";
  }
  if (const std::string problem = verification_problem(ca.get(), certificate.get(), crl.get());
      !problem.empty()) {
    return "identity_certificate " + files.identity_certificate.string() +
           " does not verify against " + "identity_ca " + files.identity_ca.string() + ": " +
           problem;
  }
  return {};
}

}  // namespace needlesteer::ipc
