#include "libsim/sexp.h"

#include "libio/files.h"

namespace stormer::sim {
namespace {

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

class Reader {
 public:
  Reader(std::string_view text, int max_depth) : text_(text), max_depth_(max_depth) {}

  bool ReadAll(std::vector<Sexp>* out, std::string* error) {
    for (;;) {
      SkipSpace();
      if (pos_ == text_.size()) return true;
      if (text_[pos_] != '(') {
        // control characters (a line break among them) as \xHH, cut (io::Clip)
        *error = "expected '(' at '" + io::Clip(Rest()) + "'";
        return false;
      }
      Sexp s;
      if (!ReadList(&s, 0, error)) return false;
      out->push_back(std::move(s));
    }
  }

 private:
  void SkipSpace() {
    while (pos_ < text_.size() && IsSpace(text_[pos_])) ++pos_;
  }

  std::string_view Rest() const {
    std::string_view r = text_.substr(pos_);
    return r.size() > 20 ? r.substr(0, 20) : r;
  }

  // At '(' : reads up to and including the matching ')'.
  bool ReadList(Sexp* list, int depth, std::string* error) {
    if (depth >= max_depth_) {
      *error = "too deeply nested";
      return false;
    }
    list->kind = Sexp::Kind::kList;
    const size_t open = pos_++;
    for (;;) {
      SkipSpace();
      if (pos_ == text_.size()) {
        *error = "missing ')'";
        return false;
      }
      const char c = text_[pos_];
      if (c == ')') {
        ++pos_;
        list->text = text_.substr(open, pos_ - open);
        return true;
      }
      Sexp item;
      if (c == '(') {
        if (!ReadList(&item, depth + 1, error)) return false;
      } else if (c == '"') {
        const size_t close = text_.find('"', pos_ + 1);
        if (close == std::string_view::npos) {
          *error = "missing '\"'";
          return false;
        }
        item.kind = Sexp::Kind::kString;
        item.text = text_.substr(pos_ + 1, close - pos_ - 1);
        pos_ = close + 1;
      } else {
        const size_t start = pos_;
        while (pos_ < text_.size() && !IsSpace(text_[pos_]) && text_[pos_] != '(' &&
               text_[pos_] != ')' && text_[pos_] != '"') {
          ++pos_;
        }
        item.text = text_.substr(start, pos_ - start);
      }
      list->items.push_back(std::move(item));
    }
  }

  std::string_view text_;
  int max_depth_;
  size_t pos_ = 0;
};

}  // namespace

bool ReadSexps(std::string_view text, int max_depth, std::vector<Sexp>* out, std::string* error) {
  return Reader(text, max_depth).ReadAll(out, error);
}

}  // namespace stormer::sim
