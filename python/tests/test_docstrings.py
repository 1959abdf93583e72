"""Every public function, class, method and property of the rdfl package says what it
takes and returns (a docstring), as help() shows it."""
import inspect

import rdfl


def public(obj):
    return [(name, value) for name, value in vars(obj).items() if not name.startswith("_")]


def doc_of(value):
    if isinstance(value, property):
        return value.__doc__ or (value.fget.__doc__ if value.fget else None)
    return getattr(value, "__doc__", None)


def test_every_public_name_has_a_docstring():
    missing = []
    for name, value in public(rdfl):
        if inspect.ismodule(value) or not callable(value):
            continue
        if not (doc_of(value) or "").strip():
            missing.append(name)
        if inspect.isclass(value):
            for member, attr in public(value):
                if callable(attr) or isinstance(attr, property) or type(attr).__name__ == "property":
                    text = doc_of(attr) or ""
                    # pybind11 puts the signature first: a docstring must say more than that
                    lines = [line for line in text.strip().splitlines() if not line.startswith(member + "(")]
                    if not "".join(lines).strip():
                        missing.append(f"{name}.{member}")
    assert not missing, f"no docstring: {missing}"
