#include "benchmarks/run_record.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>

#include "benchmarks/number_format.h"
#include "core/common/error.h"
#include "core/common/names.h"

namespace suspopt::bench {
namespace {

constexpr std::size_t kMaxIdentifierBytes = 64;
constexpr std::size_t kMaxLabelBytes = 256;
constexpr std::size_t kMaxMessageBytes = 65536;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Empty when `text` is 1 to 64 letters, digits, '_' and '-' (a suite's or a status's name); else
// why not.
std::string IdentifierProblem(const std::string& text, const char* what) {
  const std::string the = std::string("the ") + what;
  if (text.empty()) return the + " is empty";
  if (text.size() > kMaxIdentifierBytes) {
    return the + " is " + std::to_string(text.size()) + " bytes long, more than the limit of " +
           std::to_string(kMaxIdentifierBytes);
  }
  for (const char c : text) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') {
      return the + " " + Quoted(text) + " contains " + Quoted(std::string_view(&c, 1)) +
             ": expected letters, digits, '_' and '-'";
    }
  }
  return {};
}

const char* TypeName(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    case nlohmann::json::value_t::binary:
      return "binary data";
    case nlohmann::json::value_t::discarded:
      return "nothing";
    default:
      return "a number";
  }
}

// One object of a study, read key by key; every error names the key's path.
class Fields {
 public:
  Fields(const nlohmann::json& object, std::string where) : where_(std::move(where)) {
    if (!object.is_object()) Fail("", std::string("expected an object, got ") + TypeName(object));
    object_ = &object;
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw InputError(where_ + (key.empty() ? "" : "." + key) + ": " + what);
  }

  const nlohmann::json& At(const char* key) const {
    const auto it = object_->find(key);
    if (it == object_->end()) Fail(key, "missing");
    return *it;
  }
  const nlohmann::json* Find(const char* key) const {
    const auto it = object_->find(key);
    return it == object_->end() ? nullptr : &*it;
  }

  // A suite's or status's name (IdentifierProblem), or where `label` free text (TextProblem).
  std::string Text(const char* key, bool label) const {
    const nlohmann::json& j = At(key);
    if (!j.is_string()) Fail(key, std::string("expected a string, got ") + TypeName(j));
    const std::string& text = j.get_ref<const std::string&>();
    const std::string problem =
        label ? TextProblem(text, key, kMaxLabelBytes) : IdentifierProblem(text, key);
    if (!problem.empty()) Fail(key, problem);
    return text;
  }

  std::string Message(const char* key) const {
    const nlohmann::json& j = At(key);
    if (!j.is_string()) Fail(key, std::string("expected a string, got ") + TypeName(j));
    const std::string& text = j.get_ref<const std::string&>();
    if (text.size() > kMaxMessageBytes) {
      Fail(key, "a message of " + std::to_string(text.size()) + " bytes, more than the limit of " +
                    std::to_string(kMaxMessageBytes));
    }
    return text;
  }

  bool Boolean(const char* key) const {
    const nlohmann::json& j = At(key);
    if (!j.is_boolean()) Fail(key, std::string("expected true or false, got ") + TypeName(j));
    return j.get<bool>();
  }

  // A number, or null for one that is not finite.
  double NumberOrNull(const char* key) const {
    const nlohmann::json& j = At(key);
    if (j.is_null()) return kNaN;
    if (!j.is_number()) Fail(key, std::string("expected a number or null, got ") + TypeName(j));
    return j.get<double>();
  }

  double Seconds(const char* key) const {
    const nlohmann::json& j = At(key);
    if (!j.is_number()) Fail(key, std::string("expected a number of seconds, got ") + TypeName(j));
    const double v = j.get<double>();
    if (!(v >= 0.0 && v <= 1e9)) {
      char text[64];
      std::snprintf(text, sizeof text, "a time of %g s, outside [0, 1e9]", v);
      Fail(key, text);
    }
    return v;
  }

  // A whole number from 0; null reads as -1 where `nullable`.
  int Count(const char* key, bool nullable = false) const {
    const nlohmann::json& j = At(key);
    if (nullable && j.is_null()) return -1;
    if (!j.is_number_integer() || j.get<long long>() < 0 ||
        j.get<long long>() > std::numeric_limits<int>::max()) {
      Fail(key, std::string("expected a whole number from 0 to 2147483647") +
                    (nullable ? " or null" : "") + ", got " +
                    (j.is_number() ? j.dump() : TypeName(j)));
    }
    return j.get<int>();
  }

  // An object of options or quality measures: keys text, values numbers, booleans, nulls, text
  // of at most 256 bytes, and arrays and objects of them, nested at most 4 levels deep.
  nlohmann::json Table(const char* key) const {
    const nlohmann::json& j = At(key);
    if (!j.is_object()) Fail(key, std::string("expected an object, got ") + TypeName(j));
    CheckValue(j, key, 0);
    return j;
  }

  std::string Where(const char* key) const { return where_ + "." + key; }

 private:
  void CheckValue(const nlohmann::json& j, const std::string& path, int depth) const {
    if (j.is_string()) {
      const std::string problem =
          TextProblem(j.get_ref<const std::string&>(), "value", kMaxLabelBytes);
      if (!problem.empty()) Fail(path, problem);
    } else if (j.is_structured()) {
      if (depth == 4) Fail(path, "nested more than 4 levels deep");
      std::size_t k = 0;
      for (const auto& [name, value] : j.items()) {
        if (j.is_object()) {
          const std::string problem = TextProblem(name, "key", kMaxLabelBytes);
          if (!problem.empty()) Fail(path, problem);
        }
        CheckValue(value, j.is_object() ? path + "." + name : path + "[" + std::to_string(k) + "]",
                   depth + 1);
        ++k;
      }
    } else if (j.is_binary()) {
      Fail(path, "unexpected binary data");
    }
  }

  const nlohmann::json* object_ = nullptr;
  std::string where_;
};

}  // namespace

nlohmann::json ToJson(const RunRecord& r) {
  nlohmann::json history = nlohmann::json::array();
  for (const HistoryPoint& p : r.history) {
    history.push_back({p.evaluation, JsonNumber(p.best_cost), p.derivative_evaluations});
  }
  nlohmann::json x = nlohmann::json::array();
  for (double v : r.x) x.push_back(JsonNumber(v));
  return {{"suite", r.suite},
          {"problem", r.problem},
          {"start", r.start},
          {"solver", r.solver},
          {"options", r.options},
          {"status", r.status},
          {"message", r.message},
          {"solved", r.solved},
          {"cost", JsonNumber(r.cost)},
          {"quality", r.quality},
          {"parameters", r.parameters},
          {"initial_cost", JsonNumber(r.initial_cost)},
          {"x", x},
          {"gradient_norm", JsonNumber(r.gradient_norm)},
          {"iterations", r.iterations >= 0 ? nlohmann::json(r.iterations) : nlohmann::json()},
          {"evaluations", r.evaluations},
          {"derivative_evaluations", r.derivative_evaluations},
          {"history", history},
          {"time_s",
           {{"median", r.time_median_s},
            {"min", r.time_min_s},
            {"max", r.time_max_s},
            {"samples", r.time_samples_s},
            {"overhead", JsonNumber(r.overhead_s)}}}};
}

RunRecord RunRecordFromJson(const nlohmann::json& j, const std::string& where) {
  const Fields f(j, where);
  RunRecord r;
  r.suite = f.Text("suite", false);
  r.problem = f.Text("problem", true);
  r.start = f.Text("start", true);
  r.solver = f.Text("solver", true);
  r.options = f.Table("options");
  r.status = f.Text("status", false);
  r.message = f.Message("message");
  r.solved = f.Boolean("solved");
  r.cost = f.NumberOrNull("cost");
  r.quality = f.Table("quality");
  r.parameters = f.Count("parameters");
  r.initial_cost = f.NumberOrNull("initial_cost");
  r.iterations = f.Count("iterations", /*nullable=*/true);
  r.evaluations = f.Count("evaluations");
  r.derivative_evaluations = f.Count("derivative_evaluations");
  // Optional: a baseline kept in the repository leaves the histories out.
  if (const nlohmann::json* history = f.Find("history")) {
    if (!history->is_array()) {
      f.Fail("history", std::string("expected an array, got ") + TypeName(*history));
    }
    for (std::size_t k = 0; k < history->size(); ++k) {
      const nlohmann::json& p = (*history)[k];
      const std::string key = "history[" + std::to_string(k) + "]";
      const auto count = [&](std::size_t i) {
        return p[i].is_number_integer() && p[i].get<long long>() >= 0 &&
               p[i].get<long long>() <= std::numeric_limits<int>::max();
      };
      // A study written before derivative counts were recorded has pairs.
      if (!p.is_array() || p.size() < 2 || p.size() > 3 || !count(0) ||
          !(p[1].is_number() || p[1].is_null()) || (p.size() == 3 && !count(2))) {
        f.Fail(key,
               "expected [EVALUATION, COST, DERIVATIVE_EVALUATIONS]: whole numbers from 0 and a "
               "number or null (the third optional)");
      }
      r.history.push_back({.evaluation = p[0].get<int>(),
                           .best_cost = p[1].is_null() ? kNaN : p[1].get<double>(),
                           .derivative_evaluations = p.size() == 3 ? p[2].get<int>() : 0});
    }
  }
  if (const nlohmann::json* x = f.Find("x")) {
    if (!x->is_array() || x->size() > 1000000) {
      f.Fail("x", "expected an array of at most 10^6 numbers or nulls");
    }
    for (const nlohmann::json& v : *x) {
      if (!(v.is_number() || v.is_null())) f.Fail("x", "expected numbers or nulls");
      r.x.push_back(v.is_null() ? kNaN : v.get<double>());
    }
  }
  if (f.Find("gradient_norm") != nullptr) r.gradient_norm = f.NumberOrNull("gradient_norm");
  const Fields time(f.At("time_s"), f.Where("time_s"));
  r.time_median_s = time.Seconds("median");
  r.time_min_s = time.Seconds("min");
  r.time_max_s = time.Seconds("max");
  if (!(r.time_min_s <= r.time_median_s && r.time_median_s <= r.time_max_s)) {
    f.Fail("time_s", "expected min <= median <= max");
  }
  if (const nlohmann::json* overhead = time.Find("overhead"); overhead && !overhead->is_null()) {
    r.overhead_s = time.Seconds("overhead");
  }
  if (const nlohmann::json* samples = time.Find("samples")) {
    if (!samples->is_array() || samples->size() > 1000) {
      time.Fail("samples", "expected an array of at most 1000 times");
    }
    for (const nlohmann::json& v : *samples) {
      if (!v.is_number() || !(v.get<double>() >= r.time_min_s && v.get<double>() <= r.time_max_s)) {
        time.Fail("samples", "expected times within [min, max]");
      }
      r.time_samples_s.push_back(v.get<double>());
    }
  }
  return r;
}

}  // namespace suspopt::bench
