// The SVG views (src/plot), as strings; garst.Svg shows them inline in Jupyter.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "garst/plot/views.hpp"

namespace garst::python {

void bind_plot(py::module_& m) {
  using View = std::string (*)(const Scenario&, const Evaluation&, const plot::PlotOptions&);
  const std::pair<const char*, View> views[] = {{"_route_map_svg", &plot::route_map_svg},
                                                {"_gantt_svg", &plot::gantt_svg},
                                                {"_areas_svg", &plot::areas_svg}};
  for (const auto& entry : views) {
    const View view = entry.second;
    m.def(
        entry.first,
        [view](const Scenario& s, const Evaluation& e, const std::string& policy, double kappa) {
          const EvaluationOptions o = evaluation_options(policy, kappa);
          return view(s, e, {o.policy, o.kappa});
        },
        py::arg("scenario"), py::arg("evaluation"), py::arg("policy") = "skip",
        py::arg("kappa") = EvaluationOptions{}.kappa);
  }
  m.def("_convergence_svg", &plot::convergence_svg, py::arg("history"), py::arg("title") = "");
}

}  // namespace garst::python
