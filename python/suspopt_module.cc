// The `suspopt` Python module's compiled part, suspopt._suspopt (docs/python.md): a mechanism
// read from a file or YAML text, and its analysis as the columns of `suspopt analyze --out`. It
// calls the library's use cases and converts; the GIL is released while C++ works. Errors are
// Python exceptions with the library's one line (suspopt.InputError is a ValueError carrying the
// reader's "FILE:LINE: KEY: ..." text; suspopt.SweepError says where a sweep stopped).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/io/curves_output.h"
#include "core/io/mechanism_file.h"
#include "core/kinematics/mirror.h"
#include "python/arguments.h"
#include "python/axle_bindings.h"
#include "python/interruptible.h"
#include "python/problem_bindings.h"
#include "python/usecase_bindings.h"
#include "usecases/analyze.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace suspopt::python {
namespace {

// A sweep that did not reach the whole range (or not even the design position).
class SweepFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Library text shown to Python as the CLI shows it: on one line, control characters escaped.
std::string Shown(const char* message) { return Printable(message, 2000); }

using Range = std::tuple<double, double, double>;

TravelRange RangeOf(const Range& r) {
  return {.from = std::get<0>(r), .to = std::get<1>(r), .step = std::get<2>(r)};
}

NewtonOptions NewtonOf(double tolerance_mm, const std::string& predictor) {
  const std::optional<Predictor> parsed = ParsePredictor(predictor);
  if (!parsed) {
    std::string names;
    for (const std::string& name : PredictorNames()) names += (names.empty() ? "" : ", ") + name;
    throw InputError("unknown predictor " + Quoted(predictor) + " (expected one of: " + names +
                     ")");
  }
  if (!(tolerance_mm > 0.0) || !(tolerance_mm < 1.0)) {
    throw InputError("tolerance_mm must be a number of mm in (0, 1)");
  }
  return {.tolerance_mm = tolerance_mm, .predictor = *parsed};
}

// The columns as numpy arrays: a pandas DataFrame when `as_frame` (None: when pandas imports),
// else a dict in the CSV's column order.
py::object FrameOrDict(const py::dict& columns, const py::object& as_frame) {
  bool frame = false;
  py::object pandas;
  if (as_frame.is_none()) {
    try {
      pandas = py::module_::import("pandas");
      frame = true;
    } catch (const py::error_already_set&) {
      frame = false;
    }
  } else {
    frame = as_frame.cast<bool>();
    if (frame) pandas = py::module_::import("pandas");
  }
  return frame ? pandas.attr("DataFrame")(columns) : py::object(columns);
}

// `values` as a numpy array under `name`.
template <typename Values>
void Put(py::dict& columns, const std::string& name, const Values& values) {
  py::array_t<double> array(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), array.mutable_data());
  columns[py::str(name)] = std::move(array);
}

py::object ColumnsObject(const ChannelTable& table, const py::object& as_frame) {
  py::dict columns;
  for (const CurvesColumn& c : CurvesColumns(table)) Put(columns, c.name, c.values);
  return FrameOrDict(columns, as_frame);
}

// An axle's sweep (docs/axles.md): `sweep` is "bump", "roll", "steer" or a CSV file's path.
py::object AnalyzeAxleSweep(const AxleMechanism& axle, const std::string& sweep,
                            const std::optional<Range>& travel, const std::optional<Range>& rack,
                            const std::optional<Range>& roll, double tolerance_mm,
                            const std::string& predictor, bool allow_incomplete,
                            const py::object& as_frame) {
  const NewtonOptions newton = NewtonOf(tolerance_mm, predictor);
  if (!IsAxleSweepKind(sweep)) CheckedPath(sweep);
  const auto range_of = [](const std::optional<Range>& r) {
    return r ? std::optional(RangeOf(*r)) : std::nullopt;
  };
  const AxleSweepSpec spec{.sweep = sweep,
                           .travel = range_of(travel),
                           .rack = range_of(rack),
                           .roll_deg = range_of(roll),
                           .newton = newton};
  const std::optional<AxleAnalysis> analysis = Interruptible([&] {
    return std::optional(AnalyzeAxle(axle, AxlePathOf(axle, spec, axle.name()), newton));
  });
  if (!analysis->complete() && (!analysis->design_solved() || !allow_incomplete)) {
    throw SweepFailure(axle.name() + ": " + analysis->failure());
  }
  py::dict columns;
  for (const AxleColumn& c : analysis->table->columns) Put(columns, c.name, c.values);
  return FrameOrDict(columns, as_frame);
}

py::object Analyze(const Mechanism& mechanism, const std::optional<Range>& travel,
                   const py::object& rack, double tolerance_mm, const std::string& predictor,
                   bool allow_incomplete, const py::object& as_frame) {
  const NewtonOptions newton = NewtonOf(tolerance_mm, predictor);
  const bool steer = !rack.is_none() && !(py::isinstance<py::bool_>(rack) && !rack.cast<bool>());
  std::optional<TravelRange> rack_range;
  if (steer && !py::isinstance<py::bool_>(rack)) {
    const bool range =
        py::isinstance<py::sequence>(rack) && !py::isinstance<py::str>(rack) && py::len(rack) == 3;
    if (!range) {
      throw py::type_error("rack must be None, True, False or (from, to, step) in mm, not " +
                           std::string(py::str(rack.get_type().attr("__name__"))));
    }
    rack_range = RangeOf(rack.cast<Range>());
  }
  ChannelTable table;
  std::string failure;
  bool design_solved = false;
  Interruptible([&] {
    std::optional<Mechanism> swept;
    if (travel) {
      MechanismDescription description = mechanism.description();
      description.travel = RangeOf(*travel);
      swept.emplace(std::move(description));
    }
    const Mechanism& m = swept ? *swept : mechanism;
    if (steer) {
      if (!m.steering()) {
        throw InputError(m.name() + ": rack needs a steering block in the mechanism file");
      }
      SteeringAnalysis analysis = AnalyzeSteering(
          m, {.newton = newton, .rack = rack_range, .travel_grid = travel.has_value()});
      design_solved = analysis.design_solved;
      table = std::move(analysis.rows);
      if (!analysis.complete) failure = analysis.failure;
    } else {
      TravelAnalysis analysis = AnalyzeTravel(m, {.newton = newton, .with_channels = true});
      design_solved = analysis.design_solved();
      if (analysis.channels) table = std::move(*analysis.channels);
      if (!analysis.complete()) failure = analysis.failure();
    }
  });
  if (!failure.empty() && (!design_solved || !allow_incomplete)) {
    throw SweepFailure(mechanism.name() + ": " + failure);
  }
  return ColumnsObject(table, as_frame);
}

py::dict Joints(const Mechanism& mechanism) {
  py::dict joints;
  for (const ChassisJointInfo& info : mechanism.chassis_joints()) {
    py::array_t<double> p(3);
    std::copy(info.position.data(), info.position.data() + 3, p.mutable_data());
    joints[py::str(info.id)] = std::move(p);
  }
  return joints;
}

std::string ToYaml(const Mechanism& mechanism) {
  return MechanismFileText(mechanism.description());
}

std::string Repr(const Mechanism& mechanism) {
  return "<suspopt.Mechanism " + Quoted(mechanism.name()) + ": " +
         std::to_string(mechanism.links().size()) + " links, " +
         std::to_string(mechanism.chassis_joints().size()) + " chassis joints>";
}

}  // namespace
}  // namespace suspopt::python

PYBIND11_MODULE(_suspopt, m) {
  using namespace suspopt;
  using namespace suspopt::python;

  m.doc() = "suspopt's compiled core: mechanisms and their analysis (docs/python.md).";

  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<OutputError> output_error(m, "OutputError", PyExc_OSError);
  static py::exception<SweepFailure> sweep_error(m, "SweepError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(Shown(e.what()).c_str());
    } catch (const SpecError& e) {
      // A use case's field by the keyword that sets it: "design.targets" is targets=.
      const std::string& field = e.field();
      const std::string keyword = field.substr(field.rfind('.') + 1);
      input_error(Shown((keyword + ": " + e.reason()).c_str()).c_str());
    } catch (const OutputError& e) {
      output_error(Shown(e.what()).c_str());
    } catch (const SweepFailure& e) {
      sweep_error(Shown(e.what()).c_str());
    } catch (const Error& e) {
      input_error(Shown(e.what()).c_str());
    }
  });
  input_error.doc() =
      "A mechanism file, YAML text or argument that is not valid; str() is the library's one "
      "line, 'FILE:LINE: KEY: what is wrong' for a file.";
  sweep_error.doc() = "A sweep that did not reach its whole range; str() says where and why.";

  py::class_<Mechanism, std::shared_ptr<Mechanism>>(
      m, "Mechanism",
      "A suspension corner: the links between chassis and wheel carrier, the carrier points, the "
      "wheel and the travel (docs/mechanism-file.md). Immutable; thread-safe to analyse.")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& source) {
            if (text.size() > limits::kMaxInputFileBytes) {
              throw InputError(Printable(source, 200) + ": larger than " +
                               std::to_string(limits::kMaxInputFileBytes >> 20) +
                               " MiB, the limit for a mechanism file");
            }
            py::gil_scoped_release release;
            return std::make_shared<Mechanism>(ParseMechanism(text, source));
          },
          "text"_a, "source"_a = "<string>",
          "The mechanism of a mechanism file's text; `source` names it in errors.\n\n"
          "Raises InputError with 'SOURCE:LINE: KEY: ...' for text that is not a valid "
          "mechanism.")
      .def_property_readonly("name", &Mechanism::name, "The file's `name`.")
      .def_property_readonly("joints", &Joints,
                             "Chassis joints by id ('link.joint'): position [x, y, z] in mm.")
      .def_property_readonly(
          "travel",
          [](const Mechanism& self) {
            const TravelRange& t = self.description().travel;
            return Range{t.from, t.to, t.step};
          },
          "The file's travel range (from, to, step), mm of wheel-centre travel from design.")
      .def_property_readonly(
          "has_steering", [](const Mechanism& self) { return self.steering().has_value(); },
          "Whether the file has a steering rack (so that analyze(rack=...) applies).")
      .def("to_yaml", &ToYaml, "The mechanism as a mechanism file's text.")
      .def(
          "mirrored",
          [](const Mechanism& self) {
            return std::make_shared<Mechanism>(Mirrored(self.description()));
          },
          "The corner mirrored through the car's centre plane (y -> -y): the other side of the "
          "axle, with the same per-side curves (docs/library.md \"Mirrored corners\").")
      .def("__repr__", &Repr)
      .def("analyze", &Analyze, "travel"_a = py::none(), "rack"_a = py::none(), py::kw_only(),
           "tolerance_mm"_a = 1e-10, "predictor"_a = "cubic", "allow_incomplete"_a = false,
           "as_frame"_a = py::none(),
           R"(Sweeps the mechanism and returns the columns of `suspopt analyze --out`.

travel: (from, to, step) in mm of wheel travel from design; None: the file's.
rack: None or False sweeps the travel; True sweeps the file's rack range at design
    travel, (from, to, step) that rack range (mm); with `travel` as well, a travel x rack
    grid. Needs a steering block.
tolerance_mm, predictor: Newton's tolerance and first guess (previous, secant,
    quadratic, cubic), as `analyze --tolerance --predictor`.
allow_incomplete: return the positions solved when the mechanism cannot assemble over the
    whole range, instead of raising SweepError.
as_frame: True: a pandas DataFrame; False: a dict of name -> numpy array; None: a
    DataFrame when pandas imports.

Columns, in the CSV's order and units (docs/conventions.md): travel_mm, rack_mm (with a
rack), toe_deg, camber_deg, d_toe_deg, d_camber_deg, d_track_mm, d_wheelbase_mm, the wheel
centre and contact point, max_residual_mm, iterations, then every channel that applies.
Raises InputError for a bad range or option, SweepError when the design position does not
solve or (without allow_incomplete) the sweep stops early.)");

  py::class_<AxleMechanism, std::shared_ptr<AxleMechanism>>(
      m, "Axle",
      "An axle: the file's corner on the left, its mirror or a right corner's file on the right, "
      "one rack, an anti-roll bar, a heave link (docs/axles.md). Immutable; thread-safe to "
      "analyse.")
      .def_property_readonly("name", &AxleMechanism::name, "The file's `name`.")
      .def_property_readonly("mirrored", &AxleMechanism::mirrored,
                             "Whether the right corner is the left one mirrored.")
      .def_property_readonly("has_steering", &AxleMechanism::steers,
                             "Whether one rack steers both corners (analyze(\"steer\")).")
      .def(
          "corner",
          [](const AxleMechanism& self, const std::string& side) {
            if (side != "left" && side != "right") {
              throw InputError("side must be \"left\" or \"right\", not " + Quoted(side));
            }
            return std::make_shared<Mechanism>(
                self.corner(side == "left" ? Side::kLeft : Side::kRight));
          },
          "side"_a, "The left or right corner as a Mechanism (with the bar's arm as a rocker).")
      .def("analyze", &AnalyzeAxleSweep, "sweep"_a, py::kw_only(), "travel"_a = py::none(),
           "rack"_a = py::none(), "roll"_a = py::none(), "tolerance_mm"_a = 1e-10,
           "predictor"_a = "cubic", "allow_incomplete"_a = false, "as_frame"_a = py::none(),
           R"(Sweeps the axle and returns the columns of `suspopt analyze AXLE --sweep --out`.

sweep: "bump" (both wheels over `travel`), "roll" (opposite travels over `travel`, or with
    `roll` the body's roll in degrees at the design heave), "steer" (the rack over `rack`),
    or the path of a CSV file with columns travel_mm_left, travel_mm_right, rack_mm.
travel, rack, roll: (from, to, step); None: the file's travel and steering.travel.
Columns: the axle's own (roll_deg, heave_mm, track_mm, roll_centre_height_mm, ...), then
each corner's with the suffix _left or _right (docs/axles.md "Columns").
Raises InputError for a bad sweep or range, SweepError when a corner stops (without
allow_incomplete) or its design does not solve.)");

  m.def(
      "load_axle",
      [](const std::string& path) {
        CheckedPath(path);
        py::gil_scoped_release release;
        return std::make_shared<AxleMechanism>(LoadAxle(path));
      },
      "path"_a,
      "The axle of a mechanism file with an axle block (docs/axles.md).\n\n"
      "Raises InputError with 'PATH:LINE: KEY: ...' for a file that is not a valid axle.");

  m.def(
      "load",
      [](const std::string& path) {
        CheckedPath(path);
        py::gil_scoped_release release;
        return std::make_shared<Mechanism>(LoadMechanism(path));
      },
      "path"_a,
      "The mechanism of a mechanism file (YAML).\n\n"
      "Raises InputError with 'PATH:LINE: KEY: ...' for a file that is not a valid mechanism "
      "or cannot be read.");

  AddUseCaseBindings(m);
  AddAxleBindings(m);
  AddProblemBindings(m);
}
