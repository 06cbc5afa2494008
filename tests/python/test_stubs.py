"""The type stubs (springbok/_springbok.pyi) say what the module has: every
public name, every method and property of its classes, and every function's
parameters as the module takes them; and help() shows a signature with units."""
import ast
import pydoc
import re
from pathlib import Path

import springbok
import springbok._springbok as extension

STUBS = Path(springbok.__file__).with_name("_springbok.pyi")


def stub_definitions():
    tree = ast.parse(STUBS.read_text())
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    functions = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    return classes, functions


def is_typed_dict(node):
    return any(isinstance(b, ast.Name) and b.id == "TypedDict" for b in node.bases)


def stub_parameters(node):
    a = node.args
    names = [p.arg for p in a.posonlyargs + a.args + a.kwonlyargs if p.arg != "self"]
    return names + ([f"**{a.kwarg.arg}"] if a.kwarg else [])


def runtime_parameters(function):
    """The parameter names of pybind11's signature line, the docstring's first."""
    line = function.__doc__.splitlines()[0]
    inside = line[line.index("(") + 1:line.rindex(") ->")]
    parts, depth, current = [], 0, ""
    for ch in inside:
        depth += ch in "[(" and 1 or (ch in "])" and -1 or 0)
        if ch == "," and depth == 0:
            parts.append(current), (current := "")
        else:
            current += ch
    parts.append(current)
    names = [re.split(r"[:=]", p.strip())[0].strip() for p in parts if p.strip()]
    return [n for n in names if n not in ("self", "*")]


def stub_members(node):
    members = set()
    for item in node.body:
        if isinstance(item, ast.FunctionDef):
            members.add(item.name)
        elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
            members.add(item.target.id)
    return members


def public(names):
    return {n for n in names if not n.startswith("_")}


def test_every_public_name_has_its_stub_and_every_stub_its_name():
    classes, functions = stub_definitions()
    stubbed = public(functions) | public(n for n, c in classes.items() if not is_typed_dict(c))
    assert public(dir(extension)) - {"build"} == stubbed


def test_every_method_and_property_is_stubbed():
    classes, _ = stub_definitions()
    for name, node in classes.items():
        if is_typed_dict(node) or issubclass(getattr(extension, name), BaseException):
            continue
        runtime = public(dir(getattr(extension, name)))
        assert runtime == stub_members(node) - {"__init__"}, name


def test_every_function_takes_the_parameters_its_stub_names():
    classes, functions = stub_definitions()
    callables = [(getattr(extension, n), node) for n, node in functions.items()]
    for cname, cnode in classes.items():
        if is_typed_dict(cnode) or issubclass(getattr(extension, cname), BaseException):
            continue
        for item in cnode.body:
            if isinstance(item, ast.FunctionDef) and not any(
                    isinstance(d, ast.Name) and d.id == "property" for d in item.decorator_list):
                callables.append((getattr(getattr(extension, cname), item.name), item))
    for function, node in callables:
        runtime, stub = runtime_parameters(function), stub_parameters(node)
        if runtime and runtime[-1] == "**kwargs":   # keywords read by the function itself
            assert stub[:len(runtime) - 1] == runtime[:-1], node.name
        else:
            assert stub == runtime, node.name


def test_help_shows_the_signature_and_the_units():
    text = pydoc.render_doc(springbok.simulate, renderer=pydoc.plaintext)
    assert "simulate(scene: springbok._springbok.Scene, *, duration" in text and "[s]" in text
    assert "[m]" in pydoc.render_doc(springbok.Result, renderer=pydoc.plaintext)
