// DH description files: a line-oriented reader with a small expression evaluator for lengths and angles.
#include "heeltoe/io/dh_file.hpp"

#include "heeltoe/io/text_file.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <vector>

namespace heeltoe {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Recursive-descent evaluator: expr := term (('+'|'-') term)*, term := factor (('*'|'/') factor)*,
// factor := ('+'|'-') factor | number | name | '(' expr ')'.
class ExpressionParser {
 public:
  ExpressionParser(const std::string& text, const std::map<std::string, double>& constants)
      : text_(text), constants_(constants) {}

  double parse() {
    const double value = expression();
    if (pos_ != text_.size()) fail("unexpected '" + std::string(1, text_[pos_]) + "'");
    return value;
  }

 private:
  // Quotes at most 60 characters of the expression.
  [[noreturn]] void fail(const std::string& why) const {
    const std::string shown = text_.size() <= 60 ? text_ : text_.substr(0, 57) + "...";
    throw ModelError("expression '" + shown + "': " + why);
  }
  bool peek(char c) const { return pos_ < text_.size() && text_[pos_] == c; }

  double expression() {
    double value = term();
    while (peek('+') || peek('-')) {
      const char op = text_[pos_++];
      const double rhs = term();
      value = op == '+' ? value + rhs : value - rhs;
    }
    return value;
  }
  double term() {
    double value = factor();
    while (peek('*') || peek('/')) {
      const char op = text_[pos_++];
      const double rhs = factor();
      if (op == '/' && rhs == 0.0) fail("division by zero");
      value = op == '*' ? value * rhs : value / rhs;
    }
    return value;
  }
  double factor() {
    if (pos_ >= text_.size()) fail("ends early");
    const char c = text_[pos_];
    // Signs and parentheses recurse: bound their nesting, or a line of 300 000 '(' overflows the stack.
    if ((c == '+' || c == '-' || c == '(') && ++depth_ > kMaxNesting)
      fail("nests signs or parentheses more than " + std::to_string(kMaxNesting) + " deep");
    if (c == '+' || c == '-') {
      ++pos_;
      const double value = factor();
      --depth_;
      return c == '-' ? -value : value;
    }
    if (c == '(') {
      ++pos_;
      const double value = expression();
      if (!peek(')')) fail("missing ')'");
      ++pos_;
      --depth_;
      return value;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* begin = text_.c_str() + pos_;
      char* end = nullptr;
      const double value = std::strtod(begin, &end);
      if (end == begin) fail("bad number");
      pos_ += static_cast<size_t>(end - begin);
      return value;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const size_t start = pos_;
      while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) ++pos_;
      const std::string name = text_.substr(start, pos_ - start);
      const auto it = constants_.find(name);
      if (it == constants_.end()) fail("unknown name '" + name + "' (define it with `set`)");
      return it->second;
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }

  static constexpr int kMaxNesting = 100;
  const std::string& text_;
  const std::map<std::string, double>& constants_;
  size_t pos_ = 0;
  int depth_ = 0;
};

// The words of one statement and where it came from.
struct Statement {
  std::vector<std::string> words;
  std::string where;   // "<file>:<line>"
};

class Reader {
 public:
  Reader(const std::string& source) : source_(source) {
    constants_["pi"] = kPi;
    constants_["deg"] = kPi / 180.0;
  }

  DhRobot read(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      const size_t hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      Statement s;
      s.where = source_ + ":" + std::to_string(number);
      std::istringstream words(line);
      for (std::string w; words >> w;) s.words.push_back(w);
      if (!s.words.empty()) statement(s);
    }
    if (chain_) fail_at(source_, "chain '" + chain_->name() + "' is not closed by `end`");
    if (!have_robot_) fail_at(source_, "no `robot` statement");
    return robot_;
  }

  const std::map<std::string, double>& constants() const { return constants_; }

 private:
  [[noreturn]] static void fail_at(const std::string& where, const std::string& why) {
    throw ModelError(where + ": " + why);
  }

  double value(const Statement& s, size_t i, const char* what) {
    if (i >= s.words.size()) fail_at(s.where, std::string("'") + s.words[0] + "' is missing its " + what);
    double v = 0.0;
    try {
      v = evaluate_dh_expression(s.words[i], constants_);
    } catch (const ModelError& e) {
      fail_at(s.where, std::string(what) + ": " + e.what());
    }
    if (!std::isfinite(v)) fail_at(s.where, std::string(what) + " '" + s.words[i] + "' is not finite");
    return v;
  }
  Vector3 vector3(const Statement& s, size_t i, const char* what) {
    return Vector3(value(s, i, what), value(s, i + 1, what), value(s, i + 2, what));
  }

  // "mass m com x y z inertia ixx iyy izz [ixy ixz iyz]" from word i on; returns the next unread word.
  size_t inertial(const Statement& s, size_t i, Inertia& out) {
    double mass = 0.0;
    Vector3 com = Vector3::Zero();
    Matrix3 tensor = Matrix3::Zero();
    while (i < s.words.size()) {
      const std::string& key = s.words[i];
      if (key == "mass") {
        mass = value(s, i + 1, "mass");
        i += 2;
      } else if (key == "com") {
        com = vector3(s, i + 1, "centre of mass");
        i += 4;
      } else if (key == "inertia") {
        const Vector3 diagonal = vector3(s, i + 1, "inertia");
        i += 4;
        Vector3 off = Vector3::Zero();
        // Three more numbers are the products of inertia.
        if (i + 2 < s.words.size() && !is_keyword(s.words[i])) {
          off = vector3(s, i, "product of inertia");
          i += 3;
        }
        tensor << diagonal.x(), off.x(), off.y(), off.x(), diagonal.y(), off.z(), off.y(), off.z(), diagonal.z();
      } else {
        break;
      }
    }
    out = Inertia(mass, com, tensor);
    return i;
  }
  static bool is_keyword(const std::string& w) {
    return w == "mass" || w == "com" || w == "inertia" || w == "xyz" || w == "rpy" || w == "on";
  }
  // "[xyz x y z] [rpy r p y]" from word i on.
  size_t pose(const Statement& s, size_t i, Transform& out) {
    Vector3 xyz = Vector3::Zero(), rpy = Vector3::Zero();
    while (i < s.words.size()) {
      if (s.words[i] == "xyz") {
        xyz = vector3(s, i + 1, "xyz");
        i += 4;
      } else if (s.words[i] == "rpy") {
        rpy = vector3(s, i + 1, "rpy");
        i += 4;
      } else {
        break;
      }
    }
    out = Transform::from_rpy(rpy, xyz);
    return i;
  }
  void no_more(const Statement& s, size_t i) {
    if (i < s.words.size()) fail_at(s.where, "unexpected word '" + s.words[i] + "' in '" + s.words[0] + "'");
  }
  void need_chain(const Statement& s) {
    if (!chain_) fail_at(s.where, "'" + s.words[0] + "' outside a chain (open one with `chain`)");
  }
  void flush_joint(const std::string& where) {
    if (!pending_) return;
    if (pending_->link.empty()) fail_at(where, "joint '" + pending_->name + "' has no `link` line");
    chain_->add_joint(*pending_);
    pending_.reset();
  }

  void statement(const Statement& s) {
    const std::string& key = s.words[0];
    try {
      if (key != "link" && key != "joint" && pending_) {
        // A joint's `link` line must follow it directly.
        if (pending_->link.empty()) fail_at(s.where, "joint '" + pending_->name + "' must be followed by its `link`");
        flush_joint(s.where);
      }
      if (key == "robot") {
        if (s.words.size() != 2) fail_at(s.where, "usage: robot <name>");
        robot_.name = s.words[1];
        have_robot_ = true;
      } else if (key == "gravity") {
        robot_.gravity = vector3(s, 1, "gravity");
        no_more(s, 4);
      } else if (key == "set") {
        if (s.words.size() != 3) fail_at(s.where, "usage: set <name> <value>");
        const std::string& name = s.words[1];
        if (name == "pi" || name == "deg") fail_at(s.where, "'" + name + "' is predefined");
        constants_[name] = value(s, 2, "value");
      } else if (key == "root") {
        if (s.words.size() < 2) fail_at(s.where, "usage: root <link> [mass … com … inertia …]");
        robot_.root = s.words[1];
        no_more(s, inertial(s, 2, robot_.root_inertia));
      } else if (key == "chain") {
        if (chain_) fail_at(s.where, "chain '" + chain_->name() + "' is still open (close it with `end`)");
        if (s.words.size() < 4 || s.words[2] != "parent") fail_at(s.where, "usage: chain <name> parent <link> [xyz …] [rpy …]");
        Transform base;
        no_more(s, pose(s, 4, base));
        chain_.reset(new DhChain(s.words[1], base));
        chain_parent_ = s.words[3];
      } else if (key == "joint") {
        need_chain(s);
        if (pending_) fail_at(s.where, "joint '" + pending_->name + "' has no `link` line");
        if (s.words.size() < 2) fail_at(s.where, "usage: joint <name> theta … d … a … alpha …");
        pending_.reset(new DhJoint());
        pending_->name = s.words[1];
        bool theta = false, d = false, a = false, alpha = false;
        for (size_t i = 2; i < s.words.size(); i += 2) {
          const std::string& k = s.words[i];
          if (k == "type") {
            const std::string type = i + 1 < s.words.size() ? s.words[i + 1] : "";
            if (type != "revolute" && type != "prismatic")
              fail_at(s.where, "joint '" + pending_->name + "': type must be revolute or prismatic, not '" + type + "'");
            pending_->prismatic = type == "prismatic";
            continue;
          }
          const double v = value(s, i + 1, k.c_str());
          if (k == "theta") pending_->theta_offset = v, theta = true;
          else if (k == "d") pending_->d = v, d = true;
          else if (k == "a") pending_->a = v, a = true;
          else if (k == "alpha") pending_->alpha = v, alpha = true;
          else if (k == "lower") pending_->lower = v;
          else if (k == "upper") pending_->upper = v;
          else if (k == "damping") pending_->damping = v;
          else if (k == "velocity") pending_->velocity_limit = v;
          else if (k == "effort") pending_->effort_limit = v;
          else fail_at(s.where, "joint '" + pending_->name + "': unknown key '" + k + "'");
        }
        if (!(theta && d && a && alpha))
          fail_at(s.where, "joint '" + pending_->name + "' needs all four DH values: theta, d, a, alpha");
      } else if (key == "link") {
        need_chain(s);
        if (!pending_) fail_at(s.where, "`link` must follow a `joint` line");
        if (s.words.size() < 2) fail_at(s.where, "usage: link <name> [mass … com … inertia …]");
        pending_->link = s.words[1];
        no_more(s, inertial(s, 2, pending_->inertia));
        flush_joint(s.where);
      } else if (key == "frame") {
        need_chain(s);
        if (s.words.size() < 2) fail_at(s.where, "usage: frame <name> [on <k>] [xyz …] [rpy …]");
        size_t i = 2;
        int link = chain_->size();
        if (i < s.words.size() && s.words[i] == "on") {
          const double k = value(s, i + 1, "link number");
          if (k != std::floor(k)) fail_at(s.where, "link number must be an integer");
          // (Checked before the conversion: a double beyond int's range does not convert; found by fuzzing.)
          if (!(k >= 0.0 && k <= chain_->size())) fail_at(s.where, "link number out of range 0 … the links so far");
          link = static_cast<int>(k);
          i += 2;
        }
        Transform placement;
        no_more(s, pose(s, i, placement));
        chain_->add_frame(s.words[1], link, placement);
      } else if (key == "end") {
        need_chain(s);
        no_more(s, 1);
        robot_.chains.push_back(DhRobot::Attached{chain_parent_, *chain_});
        chain_.reset();
      } else {
        fail_at(s.where, "unknown statement '" + key + "'");
      }
    } catch (const ModelError& e) {
      const std::string what = e.what();
      // Messages from the chain itself do not yet say where they come from.
      if (what.compare(0, s.where.size(), s.where) == 0) throw;
      fail_at(s.where, what);
    }
  }

  std::string source_;
  std::map<std::string, double> constants_;
  DhRobot robot_;
  bool have_robot_ = false;
  std::unique_ptr<DhChain> chain_;
  std::string chain_parent_;
  std::unique_ptr<DhJoint> pending_;
};

}  // namespace

double evaluate_dh_expression(const std::string& expression, const std::map<std::string, double>& constants) {
  return ExpressionParser(expression, constants).parse();
}

DhRobot parse_dh(const std::string& text, const std::string& source, std::map<std::string, double>* constants) {
  Reader reader(source);
  DhRobot robot = reader.read(text);
  if (constants) *constants = reader.constants();
  return robot;
}

DhRobot load_dh_file(const std::string& path, std::map<std::string, double>* constants) {
  std::string text, why;
  if (!read_text_file(path, kDescriptionFileLimit, "a DH description file", text, why))
    throw ModelError(path + ": " + why);
  return parse_dh(text, path, constants);
}

}  // namespace heeltoe
