#include "eval_report.h"

#include <cstdio>
#include <sstream>

#include "nmr_deliberation/reasoning/derivation_text.h"

namespace nmr_deliberation::reasoning {
namespace {

std::string Milliseconds(double ms) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3f", ms);
  return buffer;
}

std::string Count(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

void AppendExtension(const Extension& e, const std::string& title,
                     std::ostringstream& out) {
  out << title << "\n";
  if (e.literals.empty()) out << "  (no literal)\n";
  for (const Literal& literal : e.literals) out << "  " << literal << "\n";
  out << "Applied defaults:\n";
  if (e.applied.empty()) out << "  (none)\n";
  for (const AppliedDefault& d : e.applied) {
    out << "  " << d.label << ": " << d.consequent << "\n";
  }
  out << "Blocked defaults (blocked by LITERAL, derived by RULE):\n";
  if (e.blocked.empty()) out << "  (none)\n";
  for (const BlockedDefault& d : e.blocked) {
    out << "  " << d.label << ": " << d.consequent << " (blocked by "
        << d.blocking_literal << ", derived by " << d.blocking_rule << ")\n";
  }
}

void AppendConflict(const Conflict& conflict, std::ostringstream& out) {
  if (conflict.negative.literal.empty()) {
    out << "Inconsistent observations: Cl(W_obs) derives "
        << conflict.positive.literal << "\n";
    out << FormatDerivation(conflict.positive, 2);
  } else {
    out << "Inconsistent observations: Cl(W_obs) holds both "
        << conflict.positive.literal << " and " << conflict.negative.literal
        << "\n";
    out << FormatDerivation(conflict.positive, 2);
    out << FormatDerivation(conflict.negative, 2);
  }
  out << "No extension exists under these observations.\n";
}

void JsonStrings(const std::vector<std::string>& items,
                 std::ostringstream& out) {
  out << "[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out << ", ";
    out << JsonString(items[i]);
  }
  out << "]";
}

void JsonDerivation(const Derivation& d, std::ostringstream& out) {
  out << "{\"literal\": " << JsonString(d.literal)
      << ", \"rule\": " << JsonString(d.rule)
      << ", \"by_default\": " << (d.by_default ? "true" : "false")
      << ", \"truncated\": " << (d.truncated ? "true" : "false")
      << ", \"premises\": [";
  for (std::size_t i = 0; i < d.premises.size(); ++i) {
    if (i > 0) out << ", ";
    JsonDerivation(d.premises[i], out);
  }
  out << "]}";
}

void JsonExtension(const Extension& e, std::ostringstream& out) {
  out << "{\"literals\": ";
  JsonStrings(e.literals, out);
  out << ", \"applied\": [";
  for (std::size_t i = 0; i < e.applied.size(); ++i) {
    if (i > 0) out << ", ";
    out << "{\"label\": " << JsonString(e.applied[i].label)
        << ", \"consequent\": " << JsonString(e.applied[i].consequent) << "}";
  }
  out << "], \"blocked\": [";
  for (std::size_t i = 0; i < e.blocked.size(); ++i) {
    const BlockedDefault& d = e.blocked[i];
    if (i > 0) out << ", ";
    out << "{\"label\": " << JsonString(d.label)
        << ", \"consequent\": " << JsonString(d.consequent)
        << ", \"blocking_literal\": " << JsonString(d.blocking_literal)
        << ", \"blocking_rule\": " << JsonString(d.blocking_rule) << "}";
  }
  out << "]}";
}

}  // namespace

std::string FormatText(const EvalReport& report) {
  std::ostringstream out;
  out << "Theory:";
  for (const std::string& file : report.theory.files) out << " " << file;
  out << " (" << Count(report.theory.defaults, "default") << ", "
      << Count(report.theory.w_rules, "W rule") << ")\n";
  out << "Observations: " << report.observations.size() << " literal"
      << (report.observations.size() == 1 ? "" : "s");
  if (report.observation_file) out << " from " << *report.observation_file;
  out << "\n\n";
  if (report.inconsistency) {
    AppendConflict(*report.inconsistency, out);
  } else if (report.all) {
    for (std::size_t i = 0; i < report.extensions.size(); ++i) {
      std::string title = "Extension " + std::to_string(i + 1) + " of " +
                          std::to_string(report.extensions.size()) +
                          (i == 0 ? " (the priority extension):" : ":");
      AppendExtension(report.extensions[i], title, out);
      out << "\n";
    }
    if (report.truncated) {
      out << "The enumeration stopped at " << report.extensions.size()
          << " extensions (--max); there are more.\n\n";
    }
  } else if (!report.extensions.empty()) {
    std::string title = "Extension (the priority extension";
    if (!report.multiple_checked) {
      title += "; whether there are others was not checked";
    } else if (report.multiple) {
      title += "; the theory has more than one, see --all";
    }
    AppendExtension(report.extensions.front(), title + "):", out);
    out << "\n";
  }
  if (report.why_literal) {
    if (report.why) {
      out << "Why " << *report.why_literal << ":\n"
          << FormatDerivation(*report.why, 2) << "\n";
    } else {
      out << "Why " << *report.why_literal
          << ": it is not in the priority extension.\n\n";
    }
  }
  out << "Cost: " << report.cost.inferences << " inferences, "
      << Milliseconds(report.cost.time_ms) << " ms\n";
  return out.str();
}

std::string FormatJson(const EvalReport& report) {
  std::ostringstream out;
  out << "{\"files\": ";
  JsonStrings(report.theory.files, out);
  out << ", \"theory_hash\": " << JsonString(report.theory.hash)
      << ", \"defaults\": " << report.theory.defaults
      << ", \"w_rules\": " << report.theory.w_rules << ", \"observations\": ";
  JsonStrings(report.observations, out);
  out << ", \"inconsistent\": " << (report.inconsistency ? "true" : "false");
  if (report.inconsistency) {
    out << ", \"conflict\": {\"positive\": ";
    JsonDerivation(report.inconsistency->positive, out);
    out << ", \"negative\": ";
    if (report.inconsistency->negative.literal.empty()) {
      out << "null";
    } else {
      JsonDerivation(report.inconsistency->negative, out);
    }
    out << "}";
  }
  out << ", \"extensions\": [";
  for (std::size_t i = 0; i < report.extensions.size(); ++i) {
    if (i > 0) out << ", ";
    JsonExtension(report.extensions[i], out);
  }
  out << "], \"multiple\": " << (report.multiple ? "true" : "false")
      << ", \"multiple_checked\": "
      << (report.multiple_checked ? "true" : "false")
      << ", \"truncated\": " << (report.truncated ? "true" : "false");
  if (report.why_literal) {
    out << ", \"why\": {\"literal\": " << JsonString(*report.why_literal)
        << ", \"derivation\": ";
    if (report.why) {
      JsonDerivation(*report.why, out);
    } else {
      out << "null";
    }
    out << "}";
  }
  out << ", \"inferences\": " << report.cost.inferences
      << ", \"time_ms\": " << Milliseconds(report.cost.time_ms) << "}\n";
  return out.str();
}

std::string JsonString(std::string_view text) {
  std::string json = "\"";
  for (const char c : text) {
    const unsigned char u = static_cast<unsigned char>(c);
    switch (c) {
      case '"':
        json += "\\\"";
        break;
      case '\\':
        json += "\\\\";
        break;
      case '\n':
        json += "\\n";
        break;
      case '\t':
        json += "\\t";
        break;
      case '\r':
        json += "\\r";
        break;
      default:
        if (u < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", u);
          json += buffer;
        } else {
          json += c;
        }
    }
  }
  return json + "\"";
}

}  // namespace nmr_deliberation::reasoning
