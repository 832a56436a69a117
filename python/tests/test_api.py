"""The stubs (dcshape/__init__.pyi) name what the module has, and everything public has a docstring."""

import ast
import inspect
import pathlib

import dcshape

STUBS = pathlib.Path(dcshape.__file__).with_name("__init__.pyi")


def stub_names():
    tree = ast.parse(STUBS.read_text())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            top.add(node.name)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {
                n.name if isinstance(n, ast.FunctionDef) else n.target.id
                for n in node.body
                if isinstance(n, ast.FunctionDef) or (isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name))
            }
    return top, members


def public_members(cls):
    return {n for n in vars(cls) if not n.startswith("_")}


def test_the_stubs_name_every_public_function_class_and_member():
    top, members = stub_names()
    assert set(dcshape.__all__) == top
    for name in dcshape.__all__:
        obj = getattr(dcshape, name)
        if inspect.isclass(obj) and not issubclass(obj, BaseException):
            assert public_members(obj) <= members[name], f"{name}: not in the stubs"


def test_every_public_function_and_method_has_a_docstring():
    missing = []
    for name in dcshape.__all__:
        obj = getattr(dcshape, name)
        if not (obj.__doc__ or "").strip():
            missing.append(name)
        if inspect.isclass(obj) and not issubclass(obj, BaseException):
            for m in public_members(obj):
                member = getattr(obj, m)
                doc = getattr(member, "__doc__", None) or ""
                # pybind11 writes the signature first: a docstring is more than that line.
                if callable(member) and len(doc.strip().splitlines()) < 2 and not isinstance(member, property):
                    missing.append(f"{name}.{m}")
    assert missing == [], missing
