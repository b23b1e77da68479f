// The extension module gafro._gafro_benchmark: the C++ timings of the bindings' benchmark
// (benchmark/benchmark_bindings.py). It is built beside gafro._gafro and not installed: the shipped module holds no
// benchmark code.
#include "benchmark_timings.hpp"

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>

#include <gafro_python_flags.hpp>

namespace
{
    namespace py = pybind11;

    /// Joint vectors of the Panda, one per row: pybind11/eigen.h copies any (n, 7) array of numbers into it.
    using PandaRows = Eigen::Matrix<double, Eigen::Dynamic, 7, Eigen::RowMajor>;

    double frankaInverseDynamics(const PandaRows &q, const PandaRows &dq, const PandaRows &ddq, int repeats)
    {
        if (dq.rows() != q.rows() || ddq.rows() != q.rows())
        {
            throw py::value_error("frankaInverseDynamics: Q, DQ and DDQ must have the same number of rows");
        }
        py::gil_scoped_release release;
        return gafro_python::benchmarkFrankaInverseDynamics(q.data(), dq.data(), ddq.data(), q.rows(), repeats);
    }
}  // namespace

PYBIND11_MODULE(_gafro_benchmark, m)
{
    m.doc() = "C++ timings for the bindings' benchmark, compiled with the module's flags (built beside gafro._gafro, not installed).";
    m.attr("flags") = GAFRO_PYTHON_FLAGS;
    m.def(
      "motorProduct",
      [](int count, int repeats) {
          py::gil_scoped_release release;
          return gafro_python::benchmarkMotorProduct(count, repeats);
      },
      py::arg("count") = 100000, py::arg("repeats") = 5, "ns per motor * motor (a chain of products).");
    m.def(
      "frankaForwardKinematics",
      [](const PandaRows &q, int repeats, bool matrices) {
          py::gil_scoped_release release;
          return gafro_python::benchmarkFrankaForwardKinematics(q.data(), q.rows(), repeats, matrices);
      },
      py::arg("Q"), py::arg("repeats") = 5, py::arg("matrices") = false,
      "ns per getEEMotor of the Panda over the rows of Q, shape (n, 7) (matrices: and toTransformationMatrix).");
    m.def("frankaInverseDynamics", &frankaInverseDynamics, py::arg("Q"), py::arg("DQ"), py::arg("DDQ"), py::arg("repeats") = 5,
          "ns per computeJointTorques (RNEA) of the Panda over the rows of Q, DQ, DDQ (shape (n, 7) each).");
}
