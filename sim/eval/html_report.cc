#include "sim/eval/html_report.h"

namespace dve::eval {
namespace {

std::string Escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string RenderHtmlReport(const HtmlReport& report) {
  bool any_criterion = false;
  bool all_passed = true;
  for (const ReportMetric& m : report.metrics) {
    if (m.criterion.empty()) continue;
    any_criterion = true;
    all_passed = all_passed && m.passed;
  }
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
      Escape(report.title) +
      "</title>\n<style>\nbody{font-family:sans-serif;margin:2em;max-width:1000px}\n"
      "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:4px 10px;"
      "text-align:left}\n.pass{color:#1a7f37}.fail{color:#c62828;font-weight:bold}\n"
      "figure{margin:1.5em 0}img,video{max-width:100%}\n</style>\n</head>\n<body>\n<h1>" +
      Escape(report.title) + "</h1>\n";
  for (const std::string& fact : report.facts) html += "<p>" + Escape(fact) + "</p>\n";
  if (any_criterion) {
    html += all_passed ? "<p class=\"pass\">All pass criteria met.</p>\n"
                       : "<p class=\"fail\">Pass criteria failed.</p>\n";
  }
  html += "<table>\n<tr><th>metric</th><th>value</th>";
  html += any_criterion ? "<th>criterion</th><th>result</th></tr>\n" : "</tr>\n";
  for (const ReportMetric& m : report.metrics) {
    html += "<tr><td>" + Escape(m.name) + "</td><td>" + Escape(m.value) + "</td>";
    if (any_criterion) {
      if (m.criterion.empty()) {
        html += "<td></td><td></td>";
      } else {
        html += "<td>" + Escape(m.criterion) + "</td><td class=\"" +
                (m.passed ? "pass\">pass" : "fail\">FAIL") + "</td>";
      }
    }
    html += "</tr>\n";
  }
  html += "</table>\n";
  for (const ReportFigure& f : report.figures) {
    html += "<figure>\n";
    if (EndsWith(f.file, ".mp4")) {
      html += "<video controls src=\"" + Escape(f.file) + "\"></video>\n";
    } else {
      html += "<img src=\"" + Escape(f.file) + "\" alt=\"" + Escape(f.caption) + "\">\n";
    }
    html += "<figcaption>" + Escape(f.caption) + "</figcaption>\n</figure>\n";
  }
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace dve::eval
