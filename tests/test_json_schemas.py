"""Pins every ``--json`` schema of the CLI (documented in README.md, "JSON output").

A change to a key set or a value type here is a breaking change of the
documented interface: bump the ``schema`` tag (``subdivcert-<cmd>/N``) and the
README together.
"""
from __future__ import annotations

import importlib.util
import json
from fractions import Fraction

import pytest

from subdivcert.cli import main

RAT = "rational"  # a string Fraction() parses exactly ("p/q" or "p")
OPT_RAT = "rational-or-null"


def _check(value, spec, where="$"):
    if spec == RAT:
        assert isinstance(value, str), where
        Fraction(value)
    elif spec == OPT_RAT:
        if value is not None:
            _check(value, RAT, where)
    elif isinstance(spec, dict):
        assert isinstance(value, dict), where
        assert set(value) == set(spec), f"{where}: keys {sorted(value)} != {sorted(spec)}"
        for k, s in spec.items():
            _check(value[k], s, f"{where}.{k}")
    elif isinstance(spec, list):
        assert isinstance(value, list), where
        for i, v in enumerate(value):
            _check(v, spec[0], f"{where}[{i}]")
    elif isinstance(spec, tuple):  # alternatives
        errs = []
        for s in spec:
            try:
                _check(value, s, where)
                return
            except AssertionError as e:
                errs.append(str(e))
        raise AssertionError(f"{where}: no alternative matched: {errs}")
    elif spec is None:
        assert value is None, where
    else:
        assert isinstance(value, spec) and not (spec is int and isinstance(value, bool)), f"{where}: {value!r} is not {spec}"


def _json(capsys, argv):
    rc = main(argv)
    out, err = capsys.readouterr()
    assert rc == 0, err
    return json.loads(out)


SCHEME = {"name": str, "mask": [RAT], "offset": int}

LIST = {"schema": str, "entries": [{"name": str, "kind": str, "param": (str, None), "description": str}], "parametric": [str]}

CERT_SMOOTHNESS = {"format": str, "kind": str, "claim": str, "hypotheses": [str], "scheme": SCHEME,
                   "gamma": int, "ell": int, "norm": RAT}
ANALYZE = {
    "schema": str, "scheme": SCHEME, "param": OPT_RAT,
    "support": [int], "phi_support": [int], "factor_order": int, "generation_degree": int,
    "reproduction_degree": int, "parametrization_shift": RAT, "symmetry_center": OPT_RAT, "ell_max": int,
    "smoothness": ({"gamma": int, "ell": int, "norm": RAT, "norm_decimal": str, "method": str,
                    "certificate": CERT_SMOOTHNESS}, None),
    "norm": OPT_RAT,
    "norms": [({"gamma": int, "certified": bool, "ell": int, "norm": RAT, "norm_decimal": str},
               {"gamma": int, "certified": bool, "ell_max": int})],
}
NORM = {"schema": str, "scheme": SCHEME, "param": OPT_RAT, "gamma": int, "ell": int, "method": str, "tier": str,
        "norm": OPT_RAT, "enclosure": [RAT], "lo_decimal": str, "hi_decimal": str,
        "less_than_one": (bool, None), "argmax_class": int}
LAURENT = {"mask": [RAT], "offset": int}
FAMILY = {"name": str, "param": str, "a0": LAURENT, "a1": LAURENT}
END = {"type": str, "t_in": RAT, "t_out": RAT, "open": (bool, None),
       "exact": ({"defining_poly": [str], "coefficient_order": str, "degree": int, "id": str,
                  "isolating": [RAT], "decimal": str}, None)}
RANGE = {"schema": str, "family": FAMILY, "gamma": int, "ell": int, "window": ([RAT], None), "kind": str,
         "components": [{"lower": END, "upper": END, "cover_size": int}],
         "points": [{"t": RAT, "norm": RAT, "ell": int, "inside": bool}],
         "undecided": [[RAT]],
         "certificate": (dict, None)}
HOLDER = {"schema": str, "scheme": SCHEME, "param": OPT_RAT, "lower": (str, None), "upper": (str, None),
          "exact": (str, None), "details": (dict, list, str, None)}


def test_list_schema(capsys):
    d = _json(capsys, ["list", "--json"])
    _check(d, LIST)
    assert d["schema"] == "subdivcert-list/1"
    names = {e["name"] for e in d["entries"]}
    assert {"dfh", "dfh-tension", "dgl", "clly:4", "chaikin"} <= names


@pytest.mark.parametrize("argv", [
    ["analyze", "dfh", "--ell-max", "4", "--json"],
    ["analyze", "clly:4", "--param", "1/32", "--ell-max", "5", "--json"],
    ["analyze", "1,1", "--ell-max", "2", "--json"],  # box scheme: C^0 not certified (N_l(b_0) = 1)
])
def test_analyze_schema(capsys, argv):
    d = _json(capsys, argv)
    _check(d, ANALYZE)
    assert d["schema"] == "subdivcert-analyze/1"
    if d["smoothness"] is not None:
        assert d["norm"] == d["smoothness"]["norm"]
        assert d["smoothness"]["certificate"]["kind"] == "smoothness"


@pytest.mark.parametrize("exact", [False, True])
def test_norm_schema(capsys, exact):
    d = _json(capsys, ["norm", "dfh", "--gamma", "2", "--ell", "3", "--json"] + (["--exact"] if exact else []))
    _check(d, NORM)
    assert d["schema"] == "subdivcert-norm/1"
    assert d["method"] == ("exact" if exact else "enclosure")
    assert (d["norm"] is not None) == exact
    lo, hi = map(Fraction, d["enclosure"])
    assert lo <= hi
    assert d["less_than_one"] is True


@pytest.mark.skipif(importlib.util.find_spec("subdivcert.tension") is None, reason="subdivcert.tension not available yet")
def test_range_schema(capsys):
    d = _json(capsys, ["range", "dgl", "--gamma", "1", "--ell", "4", "--window", "1/100,1/10", "--json"])
    _check(d, RANGE)
    assert d["schema"] == "subdivcert-range/2"
    assert d["kind"] in ("interval", "point", "empty")


def test_range_schema_exact_end(capsys):
    """An exact end names its coefficient order; DFH §4: the upper end of the C^2 range at
    ell = 2 is the root of 1280 w^2 + 32 w - 1, i.e. ascending coefficients [-1, 32, 1280]."""
    d = _json(capsys, ["range", "dfh-tension", "--gamma", "2", "--ell", "2", "--json"])
    _check(d, RANGE)
    (c,) = d["components"]
    ex = c["upper"]["exact"]
    assert ex["coefficient_order"] == "ascending" and ex["defining_poly"] == ["-1", "32", "1280"] and ex["degree"] == 2
    lo, hi = map(Fraction, ex["isolating"])
    assert lo * lo * 1280 + 32 * lo - 1 < 0 < hi * hi * 1280 + 32 * hi - 1
    assert c["lower"]["type"] == "degenerate" and c["lower"]["t_out"] == "0" and c["lower"]["open"] is True


def _holder_ready():
    if importlib.util.find_spec("subdivcert.holder") is None:
        return False
    import subdivcert.holder as h

    return hasattr(h, "holder_bounds")


@pytest.mark.skipif(not _holder_ready(), reason="subdivcert.holder not available yet")
def test_holder_schema(capsys):
    d = _json(capsys, ["holder", "dfh", "--json"])
    _check(d, HOLDER)
    assert d["schema"] == "subdivcert-holder/1"
