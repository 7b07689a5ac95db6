"""The Typer application and its sub-commands, imported only when they run.

Start-up is part of every command's time, so the root imports no sub-command:
:class:`LazyGroup` imports a command's module when that command is invoked
(or when ``--help`` lists them all), from :data:`COMMAND_MODULES`.
"""

from __future__ import annotations

import enum
import importlib
import types
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Union, get_args, get_origin

import typer
from typer.core import TyperGroup

if TYPE_CHECKING:
    # Typer vendors its own click (``typer._click``); the separate ``click``
    # package is not a dependency, and its classes are not Typer's.
    from typer._click import Command, Parameter

from uavdsl import __version__

__all__ = ["COMMAND_MODULES", "LazyGroup", "app"]


class LazyGroup(TyperGroup):
    """A Typer group whose commands come from :data:`COMMAND_MODULES`, imported on demand.

    ``uavdsl validate`` imports :mod:`uavdsl.cli.lint` only; ``--help`` imports
    every module, in the list's order, and shows their commands in that order
    (the same text as eager registration).
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        _plain_coercion(self)

    def _load(self, module: str) -> None:
        importlib.import_module(module)
        for info in app.registered_commands:
            name = info.name or (info.callback.__name__ if info.callback else None)
            if name is None or name in self.commands:
                continue
            command = typer.main.get_command_from_info(
                info,
                pretty_exceptions_short=app.pretty_exceptions_short,
                rich_markup_mode=self.rich_markup_mode,
            )
            _plain_coercion(command)
            self.add_command(command, name)

    def get_command(self, ctx: typer.Context, cmd_name: str) -> Command | None:
        if cmd_name not in self.commands:
            declared = [m for m, names in _ENTRIES if cmd_name in names]
            undeclared = [m for m, names in _ENTRIES if not names]
            for module in declared or undeclared:
                self._load(module)
                if cmd_name in self.commands:
                    break
        return self.commands.get(cmd_name)

    def list_commands(self, ctx: typer.Context) -> list[str]:
        ordered: list[str] = []
        for module, _ in _ENTRIES:
            self._load(module)
            ordered += [
                name
                for name, command in self.commands.items()
                if _module_of(command) == module and name not in ordered
            ]
        return ordered + [name for name in self.commands if name not in ordered]


try:
    from typer._coercion import RuntimeParam as _RuntimeParam
except ImportError:  # pragma: no cover - another Typer
    _RuntimeParam = None

if _RuntimeParam is not None:

    @dataclass(frozen=True)
    class _PlainParam(_RuntimeParam):  # type: ignore[misc, valid-type]
        """Typer's runtime conversion contract, met by a plain function."""

        convert: Any = None

        def _coerce_value(self, value: Any, param: Any, ctx: typer.Context) -> Any:
            try:
                return self.convert(value)
            except (TypeError, ValueError) as exc:
                raise typer.BadParameter(str(exc), ctx=ctx, param=param) from None

else:  # pragma: no cover
    _PlainParam = None


def _plain_coercion(command: Command) -> None:
    """Convert plain parameters (text, flags, paths, choices) without Typer's pydantic adapters.

    Typer coerces values through a pydantic ``TypeAdapter``, and importing
    pydantic costs more than the rest of ``uavdsl validate``. Values of type
    ``str``, ``bool``, ``Path``, an enum or a list of them need no validation
    beyond what the conversion below does (an unknown choice is already refused
    by click's ``Choice``), so their conversion is set here, for the command's
    parameters and its ``--help`` (made when the command parses); everything
    else (numbers with ranges, custom parsers) keeps Typer's. Should Typer's
    internals change, nothing is set and Typer converts as before.
    """
    if _PlainParam is None:  # pragma: no cover - another Typer: its own conversion
        return
    own = command.get_params

    def get_params(ctx: typer.Context) -> list[Parameter]:
        params = own(ctx)
        for param in params:
            descriptor = getattr(param, "type_descriptor", None)
            if descriptor is None or getattr(param, "_runtime_param", None) is not None:
                continue
            convert = _plain_converter(descriptor.annotation, descriptor.parameter_info)
            if convert is not None:
                param._runtime_param = _PlainParam(  # type: ignore[attr-defined]
                    descriptor.parameter_info, descriptor.annotation, convert
                )
        return params

    command.get_params = get_params  # type: ignore[method-assign]


def _plain_converter(annotation: Any, info: Any) -> Any:
    """A converter for ``annotation`` when it needs no validation, else ``None``."""
    if getattr(info, "parser", None) is not None or getattr(info, "click_type", None) is not None:
        return None
    origin, args = get_origin(annotation), get_args(annotation)
    if origin in (Union, types.UnionType) and len(args) == 2 and type(None) in args:
        inner = _plain_converter(next(a for a in args if a is not type(None)), info)
        return None if inner is None else (lambda v: None if v is None else inner(v))
    if origin is list and len(args) == 1:
        inner = _plain_converter(args[0], info)
        return None if inner is None else (lambda v: [inner(x) for x in v])
    if annotation is str:
        return str
    if annotation is bool:
        return bool
    if annotation is Path:
        return lambda v: v if isinstance(v, Path) else Path(v)
    if isinstance(annotation, type) and issubclass(annotation, enum.Enum):
        return lambda v: v if isinstance(v, annotation) else annotation(v)
    return None


def _module_of(command: Command) -> str | None:
    callback: Any = getattr(command, "_uavdsl_module", None)
    if callback is not None:
        return callback
    for info in app.registered_commands:
        if info.callback is not None and (info.name or info.callback.__name__) == command.name:
            return info.callback.__module__
    return None


app = typer.Typer(
    name="uavdsl",
    help="Plan and simulate network-aware missions of UAV teams with Answer Set Programming.",
    cls=LazyGroup,
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"uavdsl {__version__}")
        raise typer.Exit(0)


@app.callback()
def _root(
    version: Annotated[
        bool,
        typer.Option("--version", callback=_version, is_eager=True, help="Print the version."),
    ] = False,
) -> None:
    """uavdsl: missions -> ASP -> plans -> simulated agents."""


# Sub-commands register themselves on `app` when their module is imported, one
# module per capability; the order here is the order of `uavdsl --help`. Each
# line is "module" or "module:command,command": naming the commands lets
# `uavdsl <command>` import that module alone (an entry without names is
# imported whenever a command is not found among the named ones).
COMMAND_MODULES = (
    "uavdsl.cli.lint:validate,lint",
    "uavdsl.cli.plan:compile,plan",
    "uavdsl.cli.check:check",
    "uavdsl.cli.simulate:simulate",
    "uavdsl.cli.render:render",
    "uavdsl.cli.export:export",
    "uavdsl.cli.evaluate:generate,evaluate,report",
    "uavdsl.cli.fmt:fmt",
    "uavdsl.cli.lsp:lsp",
)


def _entry(line: str) -> tuple[str, tuple[str, ...]]:
    module, _, names = line.partition(":")
    return module.strip(), tuple(n.strip() for n in names.split(",") if n.strip())


_ENTRIES = tuple(_entry(line) for line in COMMAND_MODULES)
