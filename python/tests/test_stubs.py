"""The stubs cannot drift: intervade/_native.pyi declares exactly the names of the native
module, with the same kinds (class, function, static method, property, class attribute), the
same parameters (names, kinds, defaults) and the same docstrings; `py.typed` ships."""

from __future__ import annotations

import ast
import inspect
import sys
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

import pytest

import intervade
from intervade import _native

PACKAGE = Path(intervade.__file__).parent
STUB_PATH = Path(__file__).resolve().parents[1] / "intervade" / "_native.pyi"
STUB_TEXT = STUB_PATH.read_text()
STUB = ast.parse(STUB_TEXT)
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
import sync_stub  # noqa: E402


def stub_classes() -> Dict[str, ast.ClassDef]:
    return {n.name: n for n in STUB.body if isinstance(n, ast.ClassDef)}


def stub_functions(body: List[ast.stmt]) -> Dict[str, List[ast.FunctionDef]]:
    out: Dict[str, List[ast.FunctionDef]] = {}
    for n in body:
        if isinstance(n, ast.FunctionDef):
            out.setdefault(n.name, []).append(n)
    return out


def decorators(f: ast.FunctionDef) -> List[str]:
    return [d.id for d in f.decorator_list if isinstance(d, ast.Name)]


def runtime_names() -> set:
    return {n for n in dir(_native) if not n.startswith("__")} | {"__version__"}


def stub_names() -> set:
    names = set()
    for n in STUB.body:
        if isinstance(n, (ast.ClassDef, ast.FunctionDef)):
            names.add(n.name)
        elif isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name):
            names.add(n.target.id)
    return names


def test_stub_declares_exactly_the_module() -> None:
    assert stub_names() == runtime_names()


def test_package_is_typed() -> None:
    assert (PACKAGE / "py.typed").exists()
    assert (PACKAGE / "_native.pyi").exists()


def test_package_reexports_the_module() -> None:
    public = {n for n in runtime_names() if not n.startswith("_")} | {"__version__"}
    assert public <= set(intervade.__all__)
    for name in public - {"test_sector_sector"}:
        assert getattr(intervade, name) is getattr(_native, name)


# --- signatures --------------------------------------------------------------------------

Param = Tuple[str, str, Any]  # (name, kind, default or NO_DEFAULT)
NO_DEFAULT = "<none>"
ANY_DEFAULT = "<any>"  # pyo3 shows a non-literal Rust default as `...`


def runtime_params(obj: Any, drop_self: bool) -> List[Param]:
    sig = inspect.signature(obj)
    out = []
    for i, p in enumerate(sig.parameters.values()):
        if drop_self and i == 0 and p.name == "self":
            continue
        kind = "positional" if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD) else p.kind.name.lower()
        if p.default is p.empty:
            default: Any = NO_DEFAULT
        elif p.default is Ellipsis:
            default = ANY_DEFAULT
        else:
            default = p.default
        out.append((p.name, kind, default))
    return out


def stub_params(f: ast.FunctionDef, drop_self: bool) -> List[Param]:
    a = f.args
    positional = a.posonlyargs + a.args
    if drop_self and positional and positional[0].arg == "self":
        positional = positional[1:]
    defaults: List[Any] = [NO_DEFAULT] * (len(positional) - len(a.defaults)) + [ast.literal_eval(d) for d in a.defaults]
    out: List[Param] = [(p.arg, "positional", d) for p, d in zip(positional, defaults)]
    if a.vararg:
        out.append((a.vararg.arg, "var_positional", NO_DEFAULT))
    for p, d in zip(a.kwonlyargs, a.kw_defaults):
        out.append((p.arg, "keyword_only", NO_DEFAULT if d is None else ast.literal_eval(d)))
    if a.kwarg:
        out.append((a.kwarg.arg, "var_keyword", NO_DEFAULT))
    return out


def same(runtime: List[Param], stub: List[Param], overloaded: bool = False) -> bool:
    """Same names and kinds; same defaults (an overload may narrow one to a Literal)."""
    if len(runtime) != len(stub):
        return False
    for (rn, rk, rd), (sn, sk, sd) in zip(runtime, stub):
        if rn != sn or rk != sk:
            return False
        if overloaded and sd in (NO_DEFAULT, True, False):
            continue
        if rd == ANY_DEFAULT:
            if sd == NO_DEFAULT:
                return False
        elif rd != sd:
            return False
    return True


def signature_cases():
    classes = stub_classes()
    for name, fs in stub_functions(STUB.body).items():
        yield pytest.param(getattr(_native, name), fs, False, id=name)
    for cname, node in classes.items():
        cls = getattr(_native, cname)
        for name, fs in stub_functions(node.body).items():
            if name == "__init__":
                yield pytest.param(cls, fs, True, id=f"{cname}.__init__")
            elif not name.startswith("__") and "property" not in decorators(fs[0]):
                static = "staticmethod" in decorators(fs[0])
                yield pytest.param(getattr(cls, name), fs, not static, id=f"{cname}.{name}")


@pytest.mark.parametrize("obj,stubs,drop_self", list(signature_cases()))
def test_signatures_match(obj: Any, stubs: List[ast.FunctionDef], drop_self: bool) -> None:
    runtime = runtime_params(obj, drop_self)
    for f in stubs:
        overloaded = "overload" in decorators(f)
        assert overloaded == (len(stubs) > 1)
        assert same(runtime, stub_params(f, drop_self), overloaded), f"runtime {runtime}\nstub    {stub_params(f, drop_self)}"


def test_config_stub_defaults_are_the_cores() -> None:
    """`Config`'s keyword defaults are the core's (pyo3 shows them as `...`): the stub's
    values must be what `Config()` holds."""
    init = stub_functions(stub_classes()["Config"].body)["__init__"][0]
    defaults = {name: d for name, _, d in stub_params(init, True) if d != NO_DEFAULT}
    held = _native.Config().to_dict()
    held["horizon"] = None  # None: the step
    assert {k: defaults[k] for k in held} == held


# --- class members ------------------------------------------------------------------------


def member_kind(cls: type, name: str) -> str:
    raw = inspect.getattr_static(cls, name)
    if isinstance(raw, staticmethod):
        return "staticmethod"
    if inspect.isdatadescriptor(raw):
        return "property"
    if callable(raw):
        return "method"
    return "classattr"


def stub_member_kinds(node: ast.ClassDef) -> Dict[str, str]:
    out: Dict[str, str] = {}
    for n in node.body:
        if isinstance(n, ast.FunctionDef):
            d = decorators(n)
            out[n.name] = "staticmethod" if "staticmethod" in d else "property" if "property" in d else "method"
        elif isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name):
            out[n.target.id] = "classattr"
    return out


@pytest.mark.parametrize("cname", sorted(stub_classes()))
def test_class_members_match(cname: str) -> None:
    cls = getattr(_native, cname)
    node = stub_classes()[cname]
    stub = stub_member_kinds(node)
    if issubclass(cls, Warning):
        # IntervadeWarning: a plain UserWarning, its message says it all.
        assert set(stub) == set()
        return
    if issubclass(cls, BaseException):
        assert set(stub) == {"field", "reason", "file"}
        return
    runtime = {n: member_kind(cls, n) for n in vars(cls) if not n.startswith("__")}
    public_stub = {n: k for n, k in stub.items() if not n.startswith("__")}
    assert public_stub == runtime
    # A constructor in the stub exactly when the class has one at runtime.
    assert ("__init__" in stub) == (cls.__text_signature__ is not None)
    for dunder in (n for n in stub if n.startswith("__") and n != "__init__"):
        assert hasattr(cls, dunder), dunder
    if "__iter__" in stub:
        assert "__iter__" in vars(cls)


# --- docstrings ---------------------------------------------------------------------------


def test_docstrings_are_the_modules() -> None:
    """`python python/tools/sync_stub.py` rewrites them when this fails."""
    assert sync_stub.synced(STUB_TEXT, _native) == STUB_TEXT


def documented_objects():
    yield "intervade._native", _native
    for name in sorted(runtime_names() - {"__version__"}):
        obj = getattr(_native, name)
        yield name, obj
        if inspect.isclass(obj) and not issubclass(obj, BaseException):
            for m in vars(obj):
                if not m.startswith("_") and member_kind(obj, m) != "classattr":
                    yield f"{name}.{m}", inspect.getattr_static(obj, m)


@pytest.mark.parametrize("name,obj", list(documented_objects()), ids=lambda v: v if isinstance(v, str) else "")
def test_everything_has_a_docstring(name: str, obj: Any) -> None:
    if isinstance(obj, staticmethod):
        obj = obj.__func__
    doc = sync_stub.runtime_docstring(obj)
    assert doc and len(doc) > 8, name
    assert all(sync_stub.stub_docstrings(STUB_TEXT).get(name.replace("intervade._native", ""), [doc]))


def test_python_helpers_are_documented() -> None:
    from intervade import _simulate, plot

    for mod in (intervade, _simulate, plot):
        assert inspect.getdoc(mod)
        for name in getattr(mod, "__all__", []):
            obj = getattr(mod, name)
            if callable(obj) and not inspect.isclass(obj) or inspect.isclass(obj):
                assert inspect.getdoc(obj), f"{mod.__name__}.{name}"
