"""Every public function of flexjac documents itself (issue 10, item 5): numpydoc-style
Parameters (naming every parameter), Returns and Raises sections; the module-level functions
also carry a type hint on every parameter and on the result."""

from __future__ import annotations

import inspect

import pytest

import flexjac
import flexjac.threed
from flexjac.effects.model import EffectModel
from tests.support.docstrings import check, documented_names, implementation, section

FUNCTIONS = [implementation(getattr(flexjac, name)) for name in flexjac.__all__
             if implementation(getattr(flexjac, name)) is not None]
C_ENTRIES = [getattr(flexjac, name) for name in flexjac.__all__ if inspect.isbuiltin(getattr(flexjac, name))]
# the methods each class defines or inherits from flexjac's own mixins (flexjac.planar.port_given)
METHODS = [(cls, name, member) for cls in (flexjac.Model, EffectModel)
           for klass in cls.__mro__ if klass.__module__.startswith("flexjac")
           for name, member in vars(klass).items()
           if inspect.isfunction(member) and not name.startswith("_")]


def test_the_lists_are_not_empty():
    """The public functions and methods are found (a test over nothing would pass)."""
    assert len(FUNCTIONS) >= 10 and len(METHODS) >= 10 and len(C_ENTRIES) >= 2


@pytest.mark.parametrize("func", FUNCTIONS, ids=lambda f: f.__name__)
def test_public_function_is_documented(func):
    check(func)


@pytest.mark.parametrize("func", C_ENTRIES, ids=lambda f: f.__name__)
def test_a_c_entry_documents_itself_as_its_python_function(func):
    """help() and inspect.signature on a public C entry show the same sections and parameters as
    its Python implementation (the text signature and docstring are copied when it is made)."""
    check(func)
    impl = implementation(func)
    assert [p.name for p in inspect.signature(func).parameters.values()] == \
        list(inspect.signature(impl).parameters)


@pytest.mark.parametrize("cls, name, method", METHODS, ids=lambda x: getattr(x, "__name__", x))
def test_public_method_is_documented(cls, name, method):
    check(method)


@pytest.mark.parametrize("func", FUNCTIONS, ids=lambda f: f.__name__)
def test_public_function_has_type_hints(func):
    sig = inspect.signature(func)
    bare = [p for p, v in sig.parameters.items() if v.annotation is inspect.Parameter.empty]
    assert not bare, f"{func.__name__}: no type hint on {bare}"
    assert sig.return_annotation is not inspect.Signature.empty, f"{func.__name__}: no result type"


def test_model_class_documents_its_constructor():
    text = section(inspect.getdoc(flexjac.Model), "Parameters")
    assert text is not None and {"folder", "backend"} <= documented_names(text)
