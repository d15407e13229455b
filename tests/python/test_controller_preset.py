"""presets/controller.toml against the C++ defaults, both ways: every field that params.hpp (and
RegionGeometry in layer_regions.hpp) declares is in the TOML with its in-class default, the TOML has
no key the headers lack, and the bindings expose exactly those fields. The headers' text is the
independent truth: it is parsed here, not read back through the bindings. Also the issue's shape
of the parameters: each field of params.hpp has one trailing comment that gives its unit."""

import re
import tomllib
from importlib import resources
from pathlib import Path

import pytest

from afnav import control

ROOT = Path(__file__).resolve().parents[2]
PARAMS_HPP = ROOT / "cpp/include/afnav/control/controller/params.hpp"
REGIONS_HPP = ROOT / "cpp/include/afnav/control/controller/layer_regions.hpp"

# type name [= default];  [// comment]
_FIELD = re.compile(r"^\s*(?P<type>[A-Za-z_][\w:<>, ]*?)\s+(?P<name>\w+)\s*(?:=\s*(?P<value>[^;]+))?;"
                    r"\s*(?://\s*(?P<comment>.*))?$")


def structs(path: Path) -> dict:
    """{struct name: [(type, name, default text or None, comment or None)]}, data members only."""
    out, name, depth = {}, None, 0
    for line in path.read_text().splitlines():
        start = re.match(r"^struct (\w+) \{", line)
        if start:
            name, depth, out[start.group(1)] = start.group(1), 1, []
            continue
        if name is None:
            continue
        depth += line.count("{") - line.count("}")
        if depth <= 0:
            name = None
            continue
        code = line.split("//")[0]
        if depth != 1 or "(" in code or code.strip().startswith(("//", "enum", "using", "static")):
            continue
        m = _FIELD.match(line)
        if m:
            out[name].append((m["type"].strip(), m["name"], m["value"], m["comment"]))
    return out


def cpp_value(ctype: str, text: str | None):
    if ctype.startswith("std::vector"):
        assert text in (None, "{}"), text
        return []
    if ctype == "bool":
        return {"true": True, "false": False}[text.strip()]
    if ctype == "int":
        return int(text)
    if ctype == "double":
        return float(text)
    raise AssertionError(f"no default parser for {ctype}")


def header_defaults() -> dict:
    """The defaults as the headers declare them, in controller.toml's shape."""
    s = {**structs(PARAMS_HPP), **structs(REGIONS_HPP)}
    out = {}
    for ctype, name, value, _ in s["ControllerParams"]:
        if ctype in s:  # a sub-struct: a table
            out[name] = {n: cpp_value(t, v) for t, n, v, _ in s[ctype]}
        elif not ctype.startswith("std::optional"):  # custom_regions: not data of the file
            out[name] = cpp_value(ctype, value)
    return out


def preset() -> dict:
    with resources.files("afnav.presets").joinpath("controller.toml").open("rb") as fh:
        return tomllib.load(fh)


def test_the_parser_reads_the_headers():
    s = structs(PARAMS_HPP)
    assert [n for _, n, _, _ in s["ArcGuardParams"]] == ["horizon_s", "margin_m"]
    assert ("double", "threshold", "0.1") == s["CollisionAvoidanceParams"][0][:3]
    d = header_defaults()
    assert d["ca"]["reverse_after_ticks"] == 4 and d["memory"]["sidelobe_envelope"] == []
    assert "custom_regions" not in d and d["stop_when_blind"] is True


def assert_same(want: dict, got: dict) -> None:
    assert set(got) == set(want), f"top-level: missing {set(want) - set(got)}, extra {set(got) - set(want)}"
    for key, value in want.items():
        if isinstance(value, dict):
            assert set(got[key]) == set(value), f"[{key}]: missing {set(value) - set(got[key])}, " \
                                                f"extra {set(got[key]) - set(value)}"
            for field, default in value.items():
                assert got[key][field] == default, f"{key}.{field}"
                assert type(got[key][field]) is type(default), f"{key}.{field}: {type(got[key][field])}"
        else:
            assert got[key] == value and type(got[key]) is type(value), key


def test_the_preset_has_every_cpp_field_with_its_default_and_nothing_else():
    assert_same(header_defaults(), preset())


def test_the_bindings_expose_exactly_the_cpp_fields():
    want = header_defaults()
    assert control.params_to_dict(control.ControllerParams()) == want
    assert control.params_to_dict(control.load_params()) == want


@pytest.mark.parametrize("mutate, message", [
    (lambda t: t["memory"].pop("horizon_s"), "missing {'horizon_s'}"),
    (lambda t: t["aff"].update(min_line_cells=10), "extra {'min_line_cells'}"),
    (lambda t: t.update(energy_cap=1000.0), "extra {'energy_cap'}"),
    (lambda t: t.pop("clutter_floor"), "missing {'clutter_floor'}"),
    (lambda t: t["oa"].update(threshold=0.06), "oa.threshold"),
    (lambda t: t["ca"].update(reverse_after_ticks=4.0), "ca.reverse_after_ticks"),
])
def test_the_comparison_fails_on_a_missing_an_extra_or_a_changed_key(mutate, message):
    table = preset()
    mutate(table)
    with pytest.raises(AssertionError, match=re.escape(message)):
        assert_same(header_defaults(), table)


def test_every_field_has_one_comment_with_its_unit():
    s = structs(PARAMS_HPP)
    tables = {**s, **structs(REGIONS_HPP)}
    fields = [(struct, f) for struct, members in s.items() if struct != "ControllerParams"
              for f in members]
    fields += [("ControllerParams", f) for f in s["ControllerParams"]
               if f[0] not in tables and not f[0].startswith("std::optional")]
    for struct, (_, name, _, comment) in fields:
        assert comment, f"{struct}::{name} has no trailing comment"
        assert re.search(r"\[[^\]]+\]", comment), f"{struct}::{name}: no [unit] in '{comment}'"
    # At most 35 of them (with custom_regions and RegionGeometry's at most 4: at most 40).
    assert len(fields) <= 35, len(fields)
