// A tiny, strict XML reader for tests: checks that an SVG document is well-formed (one root,
// balanced and properly nested tags, quoted unique attributes, only the predefined or
// numeric entities, no stray '<' or '&') and gives a small tree to query for the expected
// series. Header-only; no dependency.
#pragma once

#include <cctype>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sdhcal::testing {

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;  ///< values unescaped
  std::vector<XmlElement> children;
  std::string text;  ///< character data directly inside, unescaped

  /// The value of attribute `key`, or nullptr.
  const std::string* Attribute(const std::string& key) const {
    for (const auto& [k, v] : attributes) {
      if (k == key) return &v;
    }
    return nullptr;
  }
  bool AttributeIs(const std::string& key, const std::string& value) const {
    const std::string* v = Attribute(key);
    return v && *v == value;
  }
};

class XmlParser {
 public:
  explicit XmlParser(const std::string& doc) : s_(doc) {}

  /// Parses the whole document into *root. Returns false with a message (and the byte
  /// offset) in *error when it is not well-formed.
  bool Parse(XmlElement* root, std::string* error) {
    *root = XmlElement();
    try {
      SkipProlog();
      if (!Peek('<')) Fail("no root element");
      ParseElement(root);
      SkipMisc();
      if (pos_ != s_.size()) Fail("content after the root element");
      return true;
    } catch (const std::string& e) {
      *error = e;
      return false;
    }
  }

 private:
  [[noreturn]] void Fail(const std::string& why) {
    throw why + " at byte " + std::to_string(pos_);
  }
  bool Peek(char c) const { return pos_ < s_.size() && s_[pos_] == c; }
  bool StartsWith(const char* t) const { return s_.compare(pos_, std::char_traits<char>::length(t), t) == 0; }
  void SkipSpace() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  void SkipPast(const char* end, const char* what) {
    const size_t e = s_.find(end, pos_);
    if (e == std::string::npos) Fail(std::string("unterminated ") + what);
    pos_ = e + std::char_traits<char>::length(end);
  }
  void SkipMisc() {
    for (;;) {
      SkipSpace();
      if (StartsWith("<!--")) {
        SkipPast("-->", "comment");
      } else if (StartsWith("<?")) {
        SkipPast("?>", "processing instruction");
      } else {
        return;
      }
    }
  }
  void SkipProlog() {
    SkipMisc();
    if (StartsWith("<!DOCTYPE")) {
      SkipPast(">", "doctype");
      SkipMisc();
    }
  }
  static bool NameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == ':' || (static_cast<unsigned char>(c) >= 0x80);
  }
  std::string Name() {
    const size_t start = pos_;
    if (pos_ >= s_.size() || !(std::isalpha(static_cast<unsigned char>(s_[pos_])) ||
                               s_[pos_] == '_' || s_[pos_] == ':')) {
      Fail("bad name");
    }
    while (pos_ < s_.size() && NameChar(s_[pos_])) ++pos_;
    return s_.substr(start, pos_ - start);
  }
  // Unescapes character data up to (not including) `stop`; rejects a stray '<' or '&'.
  std::string CharData(char stop) {
    std::string out;
    while (pos_ < s_.size() && s_[pos_] != stop) {
      const char c = s_[pos_];
      if (c == '<') Fail("'<' inside an attribute value");
      if (c == '&') {
        const size_t semi = s_.find(';', pos_);
        if (semi == std::string::npos || semi - pos_ > 10) Fail("bad entity");
        const std::string ent = s_.substr(pos_ + 1, semi - pos_ - 1);
        if (ent == "amp") out += '&';
        else if (ent == "lt") out += '<';
        else if (ent == "gt") out += '>';
        else if (ent == "quot") out += '"';
        else if (ent == "apos") out += '\'';
        else if (ent.size() > 1 && ent[0] == '#') out += '?';
        else Fail("unknown entity &" + ent + ";");
        pos_ = semi + 1;
        continue;
      }
      out += c;
      ++pos_;
    }
    return out;
  }
  void ParseElement(XmlElement* e) {
    ++pos_;  // '<'
    e->name = Name();
    for (;;) {
      const size_t before = pos_;
      SkipSpace();
      if (StartsWith("/>")) {
        pos_ += 2;
        return;
      }
      if (Peek('>')) {
        ++pos_;
        break;
      }
      if (pos_ == before) Fail("no space before an attribute of <" + e->name + ">");
      const std::string key = Name();
      if (e->Attribute(key)) Fail("attribute '" + key + "' repeated in <" + e->name + ">");
      SkipSpace();
      if (!Peek('=')) Fail("attribute '" + key + "' without a value");
      ++pos_;
      SkipSpace();
      if (!Peek('"') && !Peek('\'')) Fail("unquoted attribute '" + key + "'");
      const char quote = s_[pos_++];
      std::string value = CharData(quote);
      if (!Peek(quote)) Fail("unterminated attribute '" + key + "'");
      ++pos_;
      e->attributes.emplace_back(key, std::move(value));
    }
    // Content.
    for (;;) {
      if (pos_ >= s_.size()) Fail("<" + e->name + "> is not closed");
      if (StartsWith("</")) {
        pos_ += 2;
        const std::string end = Name();
        if (end != e->name) Fail("</" + end + "> closes <" + e->name + ">");
        SkipSpace();
        if (!Peek('>')) Fail("bad end tag");
        ++pos_;
        return;
      }
      if (StartsWith("<!--")) {
        SkipPast("-->", "comment");
      } else if (StartsWith("<![CDATA[")) {
        const size_t start = pos_ + 9;
        SkipPast("]]>", "CDATA");
        e->text += s_.substr(start, pos_ - 3 - start);
      } else if (Peek('<')) {
        e->children.emplace_back();
        ParseElement(&e->children.back());
      } else {
        e->text += CharData('<');
      }
    }
  }

  const std::string& s_;
  size_t pos_ = 0;
};

/// Parses `doc`; returns false and sets *error when it is not well-formed XML.
inline bool ParseXml(const std::string& doc, XmlElement* root, std::string* error) {
  return XmlParser(doc).Parse(root, error);
}

/// Visits `e` and every descendant, depth first.
inline void VisitXml(const XmlElement& e, const std::function<void(const XmlElement&)>& fn) {
  fn(e);
  for (const XmlElement& c : e.children) VisitXml(c, fn);
}

/// Number of elements (any depth) for which `pred` is true.
inline int CountXml(const XmlElement& root, const std::function<bool(const XmlElement&)>& pred) {
  int n = 0;
  VisitXml(root, [&](const XmlElement& e) { n += pred(e) ? 1 : 0; });
  return n;
}

/// Every <text> element's content, in document order.
inline std::vector<std::string> XmlTexts(const XmlElement& root) {
  std::vector<std::string> out;
  VisitXml(root, [&](const XmlElement& e) {
    if (e.name == "text") out.push_back(e.text);
  });
  return out;
}

}  // namespace sdhcal::testing
