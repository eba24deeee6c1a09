#include "exo/config/diff.hpp"

#include <map>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/config/schema.hpp"

namespace exo::config {
namespace {

using nlohmann::json;

// Flattens a body into path -> leaf. Arrays of objects with a "level" key are keyed by it, so
// that a removed level does not shift the others; `meta` is the layout path without indices.
struct Leaf {
  json value;
  std::string meta_path;
};

void flatten(const json& v, const std::string& path, const std::string& meta,
             std::map<std::string, Leaf>& out) {
  auto join = [](const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  };
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it)
      flatten(it.value(), join(path, it.key()), join(meta, it.key()), out);
    return;
  }
  if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      const json& e = v[i];
      const std::string key =
          (e.is_object() && e.contains("level") && e["level"].is_number_integer())
              ? "[level=" + std::to_string(e["level"].get<std::int64_t>()) + "]"
              : "[" + std::to_string(i) + "]";
      flatten(e, path + key, meta, out);
    }
    return;
  }
  out[path] = {v, meta};
}

std::string show(const json& v, const FieldNode* f) {
  if (v.is_number() && f != nullptr && f->type == FieldType::Real)
    return formatNumber(f->param.unit.toDisplay(v.get<double>()), 6);
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::string levelPrefix(const std::string& path) {
  const auto open = path.find("[level=");
  if (open == std::string::npos) return {};
  return path.substr(0, path.find(']', open) + 1);
}

}  // namespace

ReadResult readForDiff(const std::string& path, const PublicKey* key) {
  ReadOptions opt;
  opt.public_key = key;
  opt.validate = false;
  return readConfigFile(path, opt);
}

ConfigDiff diffConfigs(const ReadResult& a, const ReadResult& b) {
  for (const ReadResult* r : {&a, &b})
    if (r->body.is_null())
      throw InputError("file", "cannot compare: " + (r->messages.empty() ? std::string("no body")
                                                                         : r->messages.front()));
  ConfigDiff d;
  std::map<std::string, Leaf> fa, fb;
  flatten(a.body, "", "", fa);
  flatten(b.body, "", "", fb);
  // Whole levels added or removed are reported once, not field by field.
  std::map<std::string, bool> level_in_a, level_in_b;
  for (const auto& [p, l] : fa)
    if (auto lp = levelPrefix(p); !lp.empty()) level_in_a[lp] = true;
  for (const auto& [p, l] : fb)
    if (auto lp = levelPrefix(p); !lp.empty()) level_in_b[lp] = true;
  for (const auto& [lp, _] : level_in_a)
    if (!level_in_b.count(lp))
      d.changes.push_back({FieldChange::Kind::Removed, lp, json(), json(), "", "level removed"});
  for (const auto& [lp, _] : level_in_b)
    if (!level_in_a.count(lp))
      d.changes.push_back({FieldChange::Kind::Added, lp, json(), json(), "", "level added"});

  std::map<std::string, bool> paths;
  for (const auto& [p, l] : fa) paths[p] = true;
  for (const auto& [p, l] : fb) paths[p] = true;
  for (const auto& [p, _] : paths) {
    const std::string lp = levelPrefix(p);
    if (!lp.empty() && (!level_in_a.count(lp) || !level_in_b.count(lp))) continue;
    const auto ia = fa.find(p), ib = fb.find(p);
    const std::string meta = ia != fa.end() ? ia->second.meta_path : ib->second.meta_path;
    const FieldNode* f = findBodyField(meta);
    const std::string unit =
        (f != nullptr && (f->type == FieldType::Real || f->type == FieldType::Integer))
            ? f->param.unit.si
            : "";
    const std::string shown_unit =
        (f != nullptr && f->type == FieldType::Real) ? f->param.unit.symbol : unit;
    const std::string suffix = shown_unit.empty() ? "" : " " + shown_unit;
    if (ia == fa.end()) {
      d.changes.push_back({FieldChange::Kind::Added, p, json(), ib->second.value, unit,
                           "added: " + show(ib->second.value, f) + suffix});
    } else if (ib == fb.end()) {
      d.changes.push_back({FieldChange::Kind::Removed, p, ia->second.value, json(), unit,
                           "removed (was " + show(ia->second.value, f) + suffix + ")"});
    } else if (ia->second.value != ib->second.value) {
      const json& o = ia->second.value;
      const json& n = ib->second.value;
      std::string text = show(o, f) + " -> " + show(n, f) + suffix;
      if (o.is_number_integer() && n.is_number_integer()) {
        const long long delta = n.get<long long>() - o.get<long long>();
        text += " (" + std::string(delta >= 0 ? "+" : "") + std::to_string(delta) + ")";
      } else if (o.is_number() && n.is_number()) {
        double delta = n.get<double>() - o.get<double>();
        if (f != nullptr && f->type == FieldType::Real) delta = f->param.unit.toDisplay(delta);
        text += " (" + std::string(delta >= 0 ? "+" : "") + formatNumber(delta, 6) + ")";
      }
      d.changes.push_back({FieldChange::Kind::Changed, p, o, n, unit, text});
    }
  }
  d.same_body = d.changes.empty();
  d.version_changed = a.file_version != b.file_version;
  d.signature_changed =
      a.sha256 != b.sha256 || a.key_id != b.key_id || a.signed_file != b.signed_file;
  return d;
}

}  // namespace exo::config
