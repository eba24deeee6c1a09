// exostudio-cli diff A B: what changes, by meaning, if B replaces A on the device
// (docs/decisions.md D-CONFIG-8). Exit 0 when both files could be compared.

#include <iostream>
#include <tuple>

#include "command.hpp"
#include "exo/common/check.hpp"
#include "exo/config/diff.hpp"
#include "exo/config/key_files.hpp"
#include "output.hpp"

namespace exo::cli {
namespace {

struct DiffFlags {
  std::string a, b;
  std::string pubkey;
  OutputFlags out;
};

void runDiff(const DiffFlags& f) {
  using namespace exo::config;
  std::optional<PublicKey> key;
  if (!f.pubkey.empty()) key = loadPublicKey(f.pubkey);
  const ReadResult ra = readForDiff(f.a, key ? &*key : nullptr);
  const ReadResult rb = readForDiff(f.b, key ? &*key : nullptr);
  // Name the file that cannot be compared, with every reason (D-BAD-DEV-4).
  for (const auto& [label, path, r] : {std::tuple{"A", &f.a, &ra}, std::tuple{"B", &f.b, &rb}}) {
    if (!r->body.is_null()) continue;
    std::string msg = "cannot compare: file " + std::string(label) + " '" + *path +
                      "' is refused (" + toString(r->status) + ")";
    for (const auto& m : r->messages) msg += "\n  " + m;
    throw InputError(label == std::string("A") ? "a" : "b", msg);
  }
  const ConfigDiff d = diffConfigs(ra, rb);
  auto fileJson = [](const std::string& path, const ReadResult& r) {
    return nlohmann::json{{"path", path},
                          {"status", toString(r.status)},
                          {"format_version", r.file_version},
                          {"sha256", r.sha256},
                          {"key_id", r.key_id},
                          {"signed", r.signed_file},
                          {"signature_verified", r.signature_checked}};
  };
  if (f.out.json) {
    nlohmann::json changes = nlohmann::json::array();
    for (const auto& c : d.changes) {
      const char* kind = c.kind == FieldChange::Kind::Changed ? "changed"
                         : c.kind == FieldChange::Kind::Added ? "added"
                                                              : "removed";
      changes.push_back({{"kind", kind},
                         {"path", c.path},
                         {"old", c.old_value},
                         {"new", c.new_value},
                         {"unit", c.unit},
                         {"text", c.text}});
    }
    printJson(
        {{"command", "diff"},
         {"inputs",
          {{"a", f.a},
           {"b", f.b},
           {"pubkey", f.pubkey.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.pubkey)}}},
         {"a", fileJson(f.a, ra)},
         {"b", fileJson(f.b, rb)},
         {"same_meaning", d.same_body},
         {"signature_only", d.signatureOnly()},
         {"version_changed", d.version_changed},
         {"changes", changes}});
    return;
  }
  for (const auto* r : {&ra, &rb})
    if (r->status != ReadStatus::Ok && r->status != ReadStatus::Unsigned)
      std::cout << "note: " << (r == &ra ? f.a : f.b) << ": " << r->messages.front() << '\n';
  if (d.same_body) {
    if (d.signatureOnly())
      std::cout << "Same settings; only the signature changed (key " << ra.key_id << " -> "
                << rb.key_id << ")\n";
    else if (d.version_changed)
      std::cout << "Same settings; format version " << ra.file_version << " -> " << rb.file_version
                << "\n";
    else
      std::cout << "No difference\n";
    return;
  }
  std::cout << d.changes.size() << (d.changes.size() == 1 ? " change" : " changes") << " from "
            << f.a << " to " << f.b << ":\n";
  for (const auto& c : d.changes) std::cout << "  " << c.path << ": " << c.text << '\n';
  if (d.version_changed)
    std::cout << "  (format version " << ra.file_version << " -> " << rb.file_version << ")\n";
}

void registerDiff(CLI::App& app) {
  static DiffFlags flags;
  auto* cmd = app.add_subcommand(
      "diff", "Compare two device files by meaning (values with units, levels added/removed)");
  cmd->add_option("a", flags.a, "The old file (e.g. the one on the device)")->required();
  cmd->add_option("b", flags.b, "The new file")->required();
  cmd->add_option("--pubkey", flags.pubkey, "Also verify both signatures with this public key");
  cmd->add_flag("--json", flags.out.json, "Print one JSON object instead of text");
  cmd->callback([] { runDiff(flags); });
}

}  // namespace
EXO_CLI_COMMAND(diff, registerDiff);
}  // namespace exo::cli
