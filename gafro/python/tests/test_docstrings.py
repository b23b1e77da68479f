"""Python's help reads like the C++ headers: every class, method, property and function the module binds has a
docstring of its own beyond the signature lines pybind11 writes (every overload its own), and every signature names
and types its arguments (no `arg0`, no `handle`; `object` is allowed where an argument takes several kinds of values,
and the docstring then says which)."""

import importlib
import os
import pydoc
import re

import pytest

import gafro
from gafro import _gafro

# The dunders that are part of what a class offers (operators, construction, indexing): documented like methods. The
# other dunders (__repr__, __str__, __reduce__) say what they do by their name; their signatures are still checked.
DOCUMENTED_DUNDERS = {
    "__init__", "__call__", "__getitem__", "__setitem__", "__len__", "__contains__", "__iter__",
    "__mul__", "__rmul__", "__add__", "__radd__", "__sub__", "__rsub__", "__xor__", "__rxor__", "__or__", "__ror__",
    "__and__", "__rand__", "__truediv__", "__rtruediv__", "__matmul__", "__rmatmul__", "__neg__", "__pos__", "__invert__",
    "__eq__", "__ne__", "__lt__", "__le__", "__gt__", "__ge__",
}  # fmt: skip

UNNAMED_OR_UNTYPED = re.compile(r"\barg\d+\b|\bhandle\b")


def is_pybind11_function(value):
    return type(value).__name__ == "builtin_function_or_method" and isinstance(getattr(value, "__doc__", None), str)


def is_enum(cls):
    return "__members__" in dir(cls) and hasattr(cls, "__entries")


def overloads(name, doc):
    """The (signature line, text) of each overload in a pybind11 docstring."""
    lines = doc.split("\n")
    if len(lines) > 1 and lines[1] == "Overloaded function.":
        parts = re.split(r"^\d+\. (?=" + re.escape(name) + r"\()", "\n".join(lines[2:]), flags=re.M)
        chunks = parts[1:]
    else:
        chunks = [doc]
    result = []
    for chunk in chunks:
        signature, _, text = chunk.partition("\n")
        result.append((signature, text.strip()))
    return result


def classes(scope, prefix):
    for name, value in sorted(vars(scope).items()):
        if isinstance(value, type) and not name.startswith("_") and value.__module__.startswith("gafro"):
            yield prefix + name, value
            yield from classes(value, prefix + name + ".")


def bound_items(module=_gafro):
    """(qualified name, kind, object) of every class, function, method and property of a module (gafro._gafro)."""
    items = []
    for name, value in sorted(vars(module).items()):
        if name.startswith("_"):
            continue
        if is_pybind11_function(value):
            items.append((name, "function", value))
    for qualified, cls in classes(module, ""):
        items.append((qualified, "class", cls))
        if is_enum(cls) or issubclass(cls, BaseException):
            continue
        for name, raw in sorted(vars(cls).items()):
            # Methods are instancemethod objects around the function, static methods staticmethod objects.
            value = getattr(raw, "__func__", raw)
            if isinstance(raw, property) or type(raw).__name__ == "pybind11_static_property":
                items.append((f"{qualified}.{name}", "property", raw))
            elif is_pybind11_function(value):
                items.append((f"{qualified}.{name}", "method", value))
    return items


def undocumented(name, kind, value):
    """What is missing in the docstring of one item: [] when it is complete."""
    short = name.rsplit(".", 1)[-1]
    if kind == "class":
        doc = value.__doc__ or ""
        if is_enum(value):
            text, _, members = doc.partition("Members:")
            missing = [] if text.strip() else [name]
            # pybind11 lists the members as "  name : doc", or "  name" when the value has no docstring.
            missing += [f"{name}.{line.strip()}" for line in members.split("\n") if line.strip() and " : " not in line]
            return missing
        return [] if doc.strip() else [name]
    if kind == "property":
        return [] if (value.__doc__ or "").strip() else [name]
    if short.startswith("_") and short not in DOCUMENTED_DUNDERS:
        return []
    parts = overloads(short, value.__doc__)
    if len(parts) == 1:
        return [] if parts[0][1] else [name]
    return [f"{name} (overload {k + 1}: {signature})" for k, (signature, text) in enumerate(parts) if not text]


def unreadable(name, kind, value):
    """The signatures of one item that have an unnamed (argN) or untyped (handle) argument."""
    if kind in ("class", "property"):
        # help() shows a property's own docstring, which has no signature, not the signatures of its accessors.
        return []
    short = name.rsplit(".", 1)[-1]
    return [f"{name}: {signature}" for signature, _ in overloads(short, value.__doc__) if UNNAMED_OR_UNTYPED.search(signature)]


def test_the_walk_finds_the_bound_items():
    items = {name: kind for name, kind, _ in bound_items()}
    assert items["Motor"] == "class" and items["Motor.Generator"] == "class"
    assert items["Motor.__mul__"] == items["Motor.exp"] == items["Manipulator.getJacobian"] == "method"
    assert items["solveInverseKinematics"] == items["intersect"] == "function"
    assert items["InverseKinematicsResult.q"] == items["JointLimits.lower"] == "property"
    assert len(items) > 400


def test_overloads_are_split_as_pybind11_writes_them():
    doc = "f(*args, **kwargs)\nOverloaded function.\n\n1. f(a: int) -> None\n\nOne.\n\n2. f(b: str) -> None\n"
    assert overloads("f", doc) == [("f(a: int) -> None", "One."), ("f(b: str) -> None", "")]
    assert overloads("f", "f(a: int) -> None\n\nThe doc.\n") == [("f(a: int) -> None", "The doc.")]
    assert undocumented("f", "function", type("F", (), {"__doc__": "f(a: int) -> None\n"})) == ["f"]


def test_every_class_method_property_and_function_has_a_docstring():
    missing = [entry for item in bound_items() for entry in undocumented(*item)]
    assert not missing, f"{len(missing)} items without a docstring of their own:\n  " + "\n  ".join(missing)


def test_every_argument_is_named_and_typed():
    bad = [entry for item in bound_items() for entry in unreadable(*item)]
    assert not bad, f"{len(bad)} signatures with an unnamed (argN) or untyped (handle) argument:\n  " + "\n  ".join(bad)


def test_help_of_motor_reads_like_the_header():
    text = pydoc.render_doc(gafro.Motor, renderer=pydoc.plaintext)
    assert "rigid motion" in text and "__mul__(self: gafro._gafro.Motor, other: gafro._gafro.Motor)" in text
    assert not UNNAMED_OR_UNTYPED.search(text), [line for line in text.split("\n") if UNNAMED_OR_UNTYPED.search(line)]


def test_the_walk_finds_the_batch_functions_and_the_exceptions():
    items = {name: kind for name, kind, _ in bound_items()}
    for name in ["getEEMotorBatch", "getEEMotorCoefficientsBatch", "getJacobianBatch", "getEEGeometricJacobianBatch",
                 "getEEFrameJacobianBatch", "getEEAnalyticJacobianBatch", "getMassMatrixBatch", "computeJointTorquesBatch",
                 "computeJointAccelerationsBatch"]:
        assert items["Manipulator." + name] == "method", name
    assert items["System.getMassMatrixBatch"] == items["System.computeJointTorquesBatch"] == "method"
    assert items["RobotSystemError"] == items["RobotFileError"] == items["SingularMassMatrixError"] == "class"


def test_the_batch_naming_rule_is_documented():
    assert "<single-sample name>Batch" in _gafro.__doc__
    assert "suffix Batch" in gafro.__doc__ and "DeprecationWarning" in gafro.__doc__


def test_the_deprecated_names_say_what_replaces_them():
    aliases = [(cls, name, value) for cls in (gafro.Manipulator, gafro.System) for name, value in vars(cls).items()
               if type(value).__name__ == "function"]
    assert len(aliases) == 8
    for cls, name, value in aliases:
        assert value.__doc__.startswith("Deprecated: ") and value.__name__ == name, (cls, name)
        replacement = value.__doc__.split()[1].rstrip(",")
        assert replacement.endswith("Batch") and replacement in vars(cls), (cls, name, replacement)


def test_the_benchmark_module_is_documented():
    # Built beside the module in a build with the benchmarks (CTest says so); an installed module has none.
    if os.environ.get("GAFRO_PYTHON_BENCHMARK_BUILT") == "1":
        benchmark = importlib.import_module("gafro._gafro_benchmark")
    else:
        benchmark = pytest.importorskip("gafro._gafro_benchmark")
    items = bound_items(benchmark)
    assert {name for name, _, _ in items} == {"motorProduct", "frankaForwardKinematics", "frankaInverseDynamics"}
    assert benchmark.__doc__.strip()
    assert not [entry for item in items for entry in undocumented(*item)]
    assert not [entry for item in items for entry in unreadable(*item)]
