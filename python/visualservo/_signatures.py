"""Real signatures for the calls whose keywords come from the options' field lists.

The compiled core writes the signature of `simulate`, `simulate_many`, `ServoSimulation`,
`Servo`, `ServoOptions` and `SimulationOptions` from the C++ field lists into the first line of
their docstrings (the line the type stubs are generated from). This module reads that line into
an ``inspect.Signature`` and sets it as ``__signature__``, so that ``inspect.signature``,
``help`` and IDEs show every keyword with its default, as the stubs do.
"""

from __future__ import annotations

import ast
import inspect
import math

from . import _core

__all__ = ["signature_from_doc"]

_CONSTANTS = {"math.inf": math.inf, "-math.inf": -math.inf}


def _default(node: ast.expr):
    text = ast.unparse(node)
    if text in _CONSTANTS:
        return _CONSTANTS[text]
    return ast.literal_eval(node)


def signature_from_doc(doc: str, drop_self: bool = False) -> inspect.Signature:
    """The signature written on the first line of a docstring of the compiled core.

    Parameters
    ----------
    doc : str
        A docstring whose first line is ``name(arguments) -> returns``.
    drop_self : bool, default False
        Leave out the first argument (``self`` of an ``__init__``): the signature of the class.

    Returns
    -------
    inspect.Signature
        Its annotations are the texts of the docstring's (str), its defaults Python values.

    Raises
    ------
    ValueError
        If the first line is not a signature.
    """
    line = doc.lstrip().split("\n", 1)[0]
    try:
        tree = ast.parse(f"def {line}: pass")
    except SyntaxError as error:
        raise ValueError(f"doc: its first line is not a signature: {line[:80]!r}") from error
    function = tree.body[0]
    if not isinstance(function, ast.FunctionDef):
        raise ValueError(f"doc: its first line is not a signature: {line[:80]!r}")
    args = function.args
    parameters = []

    def annotation(arg: ast.arg):
        return inspect.Parameter.empty if arg.annotation is None else ast.unparse(arg.annotation)

    positional = args.posonlyargs + args.args
    defaults = [inspect.Parameter.empty] * (len(positional) - len(args.defaults)) + [
        _default(d) for d in args.defaults
    ]
    for arg, default in zip(positional, defaults):
        parameters.append(
            inspect.Parameter(
                arg.arg,
                inspect.Parameter.POSITIONAL_OR_KEYWORD,
                default=default,
                annotation=annotation(arg),
            )
        )
    for arg, default in zip(args.kwonlyargs, args.kw_defaults):
        parameters.append(
            inspect.Parameter(
                arg.arg,
                inspect.Parameter.KEYWORD_ONLY,
                default=inspect.Parameter.empty if default is None else _default(default),
                annotation=annotation(arg),
            )
        )
    if drop_self:
        parameters = parameters[1:]
    returns = inspect.Signature.empty if function.returns is None else ast.unparse(function.returns)
    return inspect.Signature(parameters, return_annotation=returns)


for _cls in (_core.Servo, _core.ServoSimulation, _core.ServoOptions, _core.SimulationOptions):
    _cls.__signature__ = signature_from_doc(_cls.__init__.__doc__, drop_self=True)
