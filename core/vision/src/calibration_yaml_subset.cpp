#include "calibration_yaml_subset.h"

#include <cctype>
#include <vector>

namespace visnav::vision::detail {

namespace {

bool isKeyChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
}

/// Characters of a plain scalar or of a flow list's items (numbers, words, .nan, -1.5e-3).
bool isScalarChar(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 0x20 && u < 0x7f && c != '[' && c != ']' && c != '{' && c != '}' && c != '&' &&
         c != '*' && c != '!' && c != '|' && c != '>' && c != '"' && c != '\'' && c != '`' &&
         c != '@' && c != '%';
}

class Checker {
 public:
  std::optional<std::string> run(const std::string& text) {
    std::size_t pos = 0;
    while (pos <= text.size() && !error_) {
      const auto end = std::min(text.find('\n', pos), text.size());
      std::string line = text.substr(pos, end - pos);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (lineNo_ == 0 && line.rfind("\xEF\xBB\xBF", 0) == 0) line = line.substr(3);  // BOM
      ++lineNo_;
      checkLine(line);
      if (end == text.size()) break;
      pos = end + 1;
    }
    if (!error_ && inFlow_)
      fail("a list opened with '[' on line " + std::to_string(flowLine_) + " is never closed");
    return error_;
  }

 private:
  void fail(const std::string& what) {
    if (!error_) error_ = "line " + std::to_string(lineNo_) + ": " + what;
  }

  void checkLine(const std::string& line) {
    for (char c : line) {
      const auto u = static_cast<unsigned char>(c);
      if ((u < 0x20 && c != '\t') || u == 0x7f)
        return fail("control character " + std::to_string(int(u)));
    }
    if (inFlow_) return flowItems(line, 0);
    const auto first = line.find_first_not_of(' ');
    if (first == std::string::npos) return;  // blank
    if (line[first] == '\t') return fail("a tab in the indentation (YAML indents with spaces)");
    const std::string t = line.substr(first);
    if (t[0] == '#') return;  // comment
    if (t[0] == '%') {
      if (sawContent_ || first != 0) return fail("a directive after the document started");
      return;
    }
    if (t == "---" || t == "...") {
      if (first != 0) return fail("an indented document marker");
      return;
    }
    if (!sawContent_ && first != 0)
      return fail(
          "the first line of content is indented: a calibration file is a mapping "
          "starting at column 0 (\"camera_matrix: ...\")");
    sawContent_ = true;
    if (!indent(static_cast<int>(first))) return;
    std::size_t at = 0;
    std::string item = t;
    if (item == "-" || item.rfind("- ", 0) == 0) {  // a list item: "- value" or "- key: value"
      at = item.find_first_not_of(' ', 1);
      if (at == std::string::npos) {
        opensBlock_ = true;
        return;
      }
      levels_.push_back(static_cast<int>(first + at));  // the item's own mapping, if any
      item = item.substr(at);
    }
    std::size_t k = 0;
    while (k < item.size() && isKeyChar(item[k])) ++k;
    if (k > 0 && k < item.size() && item[k] == ':' &&
        (k + 1 == item.size() || item[k + 1] == ' ')) {
      const auto v = item.find_first_not_of(' ', k + 1);
      value(v == std::string::npos ? std::string() : item.substr(v));
      return;
    }
    if (at > 0) return value(item);  // "- scalar"
    fail("expected \"key: value\"");
  }

  /// Indentation rules: deeper only under a line that opened a block; shallower only back to an
  /// enclosing level.
  bool indent(int column) {
    if (column > levels_.back()) {
      if (!opensBlock_) {
        fail("indented deeper, but the line above opened no block (\"key:\" with no value)");
        return false;
      }
      levels_.push_back(column);
    } else {
      while (column < levels_.back()) levels_.pop_back();
      if (column != levels_.back()) {
        fail("the indentation matches no enclosing level");
        return false;
      }
    }
    opensBlock_ = false;
    return true;
  }

  void value(const std::string& v) {
    if (v.empty() || v[0] == '#') {
      opensBlock_ = true;
      return;
    }
    if (v.rfind("!!opencv-matrix", 0) == 0 || v.rfind("!!opencv-nd-matrix", 0) == 0) {
      const auto rest = v.substr(v[15] == '-' ? 18 : 15);
      if (rest.find_first_not_of(' ') != std::string::npos) fail("text after the matrix tag");
      opensBlock_ = true;
      return;
    }
    if (v[0] == '[') {
      inFlow_ = true;
      flowLine_ = lineNo_;
      return flowItems(v, 1);
    }
    if (v[0] == '"' || v[0] == '\'') {
      const auto close = v.find(v[0], 1);
      if (close == std::string::npos) return fail("a quoted string is not closed on its line");
      if (v[0] == '"' && v.find('\\') < close) return fail("escapes in a quoted string");
      return trailing(v.substr(close + 1));
    }
    plain(v);
  }

  void plain(const std::string& v) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i] == '#' && i > 0 && v[i - 1] == ' ') return;  // a comment ends the scalar
      if (!isScalarChar(v[i]))
        return fail(std::string("'") + v[i] +
                    "' in a value (anchors, aliases, tags, flow maps and block scalars are not "
                    "used in calibration files)");
      if (v[i] == ':' && i + 1 < v.size() && v[i + 1] == ' ') return fail("a second ': '");
    }
  }

  /// The items of a flow list from `from`: scalars separated by commas, up to the closing ']'.
  void flowItems(const std::string& s, std::size_t from) {
    for (std::size_t i = from; i < s.size(); ++i) {
      const char c = s[i];
      if (c == ']') {
        inFlow_ = false;
        return trailing(s.substr(i + 1));
      }
      if (c == '\t' || c == ',') continue;
      if (!isScalarChar(c) || c == '#')
        return fail(std::string("'") + c + "' in a list (lists of numbers or words only)");
    }
  }

  void trailing(const std::string& rest) {
    const auto r = rest.find_first_not_of(' ');
    if (r != std::string::npos && rest[r] != '#') fail("text after the value");
  }

  int lineNo_ = 0;
  int flowLine_ = 0;
  bool inFlow_ = false, sawContent_ = false, opensBlock_ = false;
  std::vector<int> levels_{0};
  std::optional<std::string> error_;
};

}  // namespace

std::optional<std::string> checkCalibrationYaml(const std::string& text) {
  return Checker().run(text);
}

}  // namespace visnav::vision::detail
