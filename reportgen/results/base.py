"""Building blocks of the results contract: the base model and pass-through value types.

``results.json`` must keep its bytes, so the models never convert a value: an
integer stays an integer, a float its exact value, and the keys come out in the
order :func:`reportgen.compute.compute` filled them. A key the computation did
not fill stays absent (optional sections and keys are not written as null).
"""

from __future__ import annotations

import json
import math
from typing import Annotated, Any

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    PlainValidator,
    PrivateAttr,
    WithJsonSchema,
    model_serializer,
    model_validator,
)


def _real(v: Any) -> Any:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ValueError(f"expected a number, got {v!r}")
    if not math.isfinite(v):
        raise ValueError(f"expected a finite number (results.json holds no NaN or infinity), got {v!r}")
    return v


def _int(v: Any) -> Any:
    if isinstance(v, bool) or not isinstance(v, int):
        raise ValueError(f"expected an integer, got {v!r}")
    return v


def _bool(v: Any) -> Any:
    if not isinstance(v, bool):
        raise ValueError(f"expected true or false, got {v!r}")
    return v


def _str(v: Any) -> Any:
    if not isinstance(v, str):
        raise ValueError(f"expected a text, got {v!r}")
    return v


#: A finite number, kept exactly as computed (an int stays an int).
Real = Annotated[Any, PlainValidator(_real), WithJsonSchema({"type": "number"})]
Int = Annotated[Any, PlainValidator(_int), WithJsonSchema({"type": "integer"})]
Bool = Annotated[Any, PlainValidator(_bool), WithJsonSchema({"type": "boolean"})]
Str = Annotated[Any, PlainValidator(_str), WithJsonSchema({"type": "string"})]
Reals = list[Real]
OptReal = Real | None
#: A table: column name -> values (lists of numbers, texts or nested lists).
Table = dict[str, Any]


def optional(description: str, **kw: Any) -> Any:
    """A result key: optional (absent unless computed) with its meaning and unit."""
    return Field(default=None, description=description, **kw)


def required(description: str, **kw: Any) -> Any:
    """A result key that every results file of this kind holds."""
    return Field(description=description, **kw)


class ResultsModel(BaseModel):
    """Base of every results section: unknown keys are errors; keys serialise in the
    order they were given, and only the keys given."""

    model_config = ConfigDict(extra="forbid", protected_namespaces=())
    _order: tuple[str, ...] = PrivateAttr(default=())

    @model_validator(mode="wrap")
    @classmethod
    def _remember_order(cls, data: Any, handler: Any) -> Any:
        obj = handler(data)
        fields = cls.model_fields
        if isinstance(data, dict):
            obj._order = tuple(k for k in data if k in fields)
        return obj

    @model_serializer(mode="wrap")
    def _in_order(self, handler: Any) -> dict[str, Any]:
        out = handler(self)
        keys = self._order or tuple(k for k in type(self).model_fields if k in self.model_fields_set)
        return {k: out[k] for k in keys if k in out}

    def to_data(self) -> dict[str, Any]:
        """The plain data of ``results.json`` (dicts, lists, numbers, texts)."""
        return self.model_dump(mode="python")

    def to_json(self) -> str:
        """Canonical ``results.json`` text."""
        return dumps(self.to_data())


def dumps(data: Any) -> str:
    """Canonical JSON text of results: key order as given, indent 1, UTF-8, no NaN."""
    return json.dumps(data, indent=1, ensure_ascii=False, allow_nan=False) + "\n"


class ScenarioInfo(ResultsModel):
    """The scenario file the results were computed from."""

    name: Str = required("scenario name (from the file)")
    title: Str = required("scenario title (from the file)")
    sha256: Str = required("SHA-256 of the scenario file's bytes as read")


class Software(ResultsModel):
    """What computed the results."""

    version: Str = required("reportgen version")
    versions: dict[str, Str] = required(
        "versions of reportgen, python, numpy, scipy, matplotlib, weasyprint, pydyf, fonttools, jinja2, pint, pydantic, "
        "pyyaml: everything that can change a number or a byte"
    )


class Check(ResultsModel):
    """One design check."""

    id: Str = required("check identifier, e.g. `resonance_range`")
    title: Str = required("what is checked")
    value: OptReal = required("the checked value in `unit` (null: the check has no number)")
    unit: Str = required("unit of `value`")
    limit: Str = required("the limit, as text")
    passed: Bool = required("the check passes")
    reason: Str = required("why it passes or fails")
