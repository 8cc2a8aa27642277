#include "app/reference.h"

#include <cctype>
#include <sstream>

#include "app/command.h"
#include "config/keys.h"
#include "core/domains/domain_spec.h"
#include "core/domains/registry.h"
#include "core/text.h"

namespace apibrm::app {

namespace {
std::string short_type(KeyType t) {
  switch (t) {
    case KeyType::boolean: return "boolean";
    case KeyType::number: return "number";
    case KeyType::integer: return "integer";
    case KeyType::string: return "string";
    case KeyType::list: return "array";
  }
  return "?";
}

std::string escape(const std::string& text) {
  std::string out;
  for (char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string numbers(const std::vector<double>& v) {
  std::string out = "[";
  for (double d : v) out += (out.size() > 1 ? ", " : "") + fmt(d);
  return out + "]";
}

void domain_section(std::ostringstream& out, const DomainSpec& s) {
  const auto d = make_domain(s.name);
  std::string citation = s.citation;
  if (!citation.empty()) citation[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(citation[0])));
  out << "### `" << s.name << "`\n\n" << citation << ". State (" << joined(d->state_names()) << "); actions "
      << joined(d->action_names()) << "; γ = " << fmt(d->discount()) << (d->tabular() ? "; finite (exact Q* and Q^π)" : "")
      << ".\n\n| parameter | default | unit | meaning |\n|---|---|---|---|\n";
  for (const ParameterSpec& p : s.parameters)
    out << "| `domain." << p.name << "` | " << (p.fallback.empty() ? "–" : "`" + p.fallback + "`") << " | " << p.unit << " | "
        << escape(p.meaning) << " |\n";
  if (s.outputs) {
    const OutputDefaults& o = *s.outputs;
    out << "\nEvaluation defaults: grid " << numbers(o.evaluation.low) << " .. " << numbers(o.evaluation.high) << " with "
        << numbers(o.evaluation.counts) << " points, " << o.runs << " runs per state, cap " << o.max_steps
        << " steps; slice " << numbers(o.slice.counts) << " points; trajectory from " << numbers(o.trajectory_start) << ", "
        << o.trajectory_steps << " steps.\n";
  }
  out << "\n";
}
}  // namespace

std::string keys_markdown() {
  std::ostringstream out;
  out << "| key | type | default | meaning |\n|---|---|---|---|\n";
  for (const std::string section : {"experiment", "domain", "sampling", "kernel", "api", "svr", "online", "evaluation", "output"})
    for (const KeySpec& k : config_keys())
      if (k.key.rfind(section + ".", 0) == 0)
        out << "| `" << k.key << "` | " << short_type(k.type) << " | `" << toml_text(k.fallback) << "` | " << escape(k.meaning)
            << " |\n";
  out << "| `domain.<parameter>` | | | a parameter of the domain (see Domains) |\n";
  return out.str();
}

std::string domains_markdown() {
  std::ostringstream out;
  for (const DomainSpec& s : domain_specs()) domain_section(out, s);
  return out.str();
}

std::string reference_markdown() {
  return "## Commands\n\n" + commands_markdown() + "## Configuration keys\n\n" + keys_markdown() + "\n## Domains\n\n" +
         domains_markdown();
}

}  // namespace apibrm::app
