// study/study_results.cpp — results.csv (RFC 4180 quoting, numbers that read back exactly) and junit.xml.
#include "study/study_results.hpp"

#include <sstream>

#include "model/yaml_reader.hpp"

namespace rf::study {

namespace {

std::string number(double v) { return model::detail::fmt(v); }

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string xml_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\n':
        out += "&#10;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string results_csv(const StudySpec& s, const std::vector<DesignOutcome>& outcomes) {
  std::ostringstream o;
  o << "design";
  for (const std::string& p : s.parameters) o << "," << csv_cell(p);
  for (const Criterion& c : s.criteria) o << "," << c.name << "," << c.name << "_margin";
  o << ",passed,status,wall_seconds,model_hash,message\n";
  for (size_t i = 0; i < s.designs.size(); ++i) {
    const Design& d = s.designs[i];
    const DesignOutcome& out = outcomes.at(i);
    o << csv_cell(d.id);
    for (double v : d.values) o << "," << number(v);
    for (size_t k = 0; k < s.criteria.size(); ++k) {
      const CriterionResult* r = k < out.evaluation.criteria.size() ? &out.evaluation.criteria[k] : nullptr;
      o << "," << (r && r->value ? number(*r->value) : "") << "," << (r && r->margin ? number(*r->margin) : "");
    }
    const bool evaluated = out.status == "passed" || out.status == "failed";
    o << "," << (evaluated ? (out.status == "passed" ? "1" : "0") : "") << ","
      << (out.status.empty() ? "not_run" : out.status) << "," << (out.status.empty() ? "" : number(out.wall_seconds))
      << "," << out.model_hash << "," << csv_cell(out.message) << "\n";
  }
  return o.str();
}

std::string junit_xml(const StudySpec& s, const std::vector<DesignOutcome>& outcomes) {
  int tests = 0, failures = 0, errors = 0, skipped = 0;
  std::ostringstream suites;
  for (size_t i = 0; i < s.designs.size(); ++i) {
    const Design& d = s.designs[i];
    const DesignOutcome& out = outcomes.at(i);
    const bool ran = out.status == "passed" || out.status == "failed";
    int t = 0, f = 0, e = 0, sk = 0;
    std::ostringstream cases;
    const std::string classname = "study." + d.id;
    if (s.criteria.empty() || !ran) {
      // One case for the run itself: what did not run has no criteria to report.
      ++t;
      cases << "    <testcase name=\"run\" classname=\"" << xml_text(classname) << "\" time=\""
            << number(out.wall_seconds) << "\">";
      if (out.status.empty()) {
        ++sk;
        cases << "<skipped message=\"not run: the study was interrupted\"/>";
      } else if (!ran) {
        ++e;
        cases << "<error type=\"" << out.status << "\" message=\"" << xml_text(out.message) << "\"/>";
      }
      cases << "</testcase>\n";
    } else {
      for (size_t k = 0; k < s.criteria.size(); ++k) {
        const Criterion& c = s.criteria[k];
        const CriterionResult& r = out.evaluation.criteria.at(k);
        ++t;
        cases << "    <testcase name=\"" << xml_text(c.name) << "\" classname=\"" << xml_text(classname) << "\">";
        if (!r.value) {
          ++e;
          cases << "<error type=\"error\" message=\"" << xml_text(r.error) << "\"/>";
        } else if (!r.passed) {
          ++f;
          cases << "<failure message=\""
                << xml_text(c.name + " = " + number(*r.value) + ", margin " + number(*r.margin)) << "\"/>";
        }
        cases << "</testcase>\n";
      }
    }
    tests += t;
    failures += f;
    errors += e;
    skipped += sk;
    suites << "  <testsuite name=\"" << xml_text(d.id) << "\" tests=\"" << t << "\" failures=\"" << f << "\" errors=\""
           << e << "\" skipped=\"" << sk << "\" time=\"" << number(out.wall_seconds) << "\">\n    <properties>\n";
    for (size_t k = 0; k < s.parameters.size(); ++k)
      suites << "      <property name=\"" << xml_text(s.parameters[k]) << "\" value=\"" << number(d.values[k])
             << "\"/>\n";
    if (!out.model_hash.empty())
      suites << "      <property name=\"model_hash\" value=\"" << xml_text(out.model_hash) << "\"/>\n";
    suites << "    </properties>\n" << cases.str() << "  </testsuite>\n";
  }
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"" << xml_text(s.title.empty() ? s.file : s.title)
    << "\" tests=\"" << tests << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" skipped=\"" << skipped
    << "\">\n"
    << suites.str() << "</testsuites>\n";
  return o.str();
}

}  // namespace rf::study
