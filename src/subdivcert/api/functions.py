"""The functions of the Python API (re-exported from :mod:`subdivcert`).

Every function validates its input as the CLI does, before any work starts:
exact rationals only (a float is refused), ``a(1) = 2`` and ``a(-1) = 0``
(a binary scheme; necessary for convergence), ``gamma`` within the factor
order, ``ell >= 1`` and small enough for memory.  Bad input raises
:class:`~subdivcert.inputs.InputError` or
:class:`~subdivcert.schemes.SchemeError` (both ``ValueError``) with a one-line
message.  Every number in a result is exact or certified; an undecided
question is "unknown", never "no".
"""
from __future__ import annotations

from fractions import Fraction
from pathlib import Path

from ..certificates import fmt_decimal
from ..inputs import InputError, as_mask, as_rational, check_ell, check_norm_size, check_range_size, resolve
from ..schemes import Family, Scheme, SchemeError
from .ranges import Range
from .results import CheckItem, CheckReport, GammaTry, Holder, Norm, Smoothness

REL_WIDTH = Fraction(1, 10 ** 9)  # `norm`: a float64 enclosure wider than this (relative) is tightened


def scheme(spec, param=None, offset: int = 0) -> Scheme:
    """A scheme from a registry name (``subdivcert list``), a mask, or a family
    and its parameter.

    ``spec`` is a name (``"dfh"``, ``"dd:4"``, ``"clly:4"`` with ``param``), a
    mask string ``"c0,c1,..."`` or a sequence of exact numbers (str, int,
    Fraction, flint, SymPy), whose first coefficient belongs to ``z**offset``.

    >>> import subdivcert as sc
    >>> sc.scheme("dfh").mask_strings()
    ['-5/128', '-7/128', '35/128', '105/128', '105/128', '35/128', '-7/128', '-5/128']
    >>> sc.scheme("clly:4", param="1/32").name
    'clly:4@omega=1/32'
    >>> sc.scheme(["1/2", 1, "1/2"], offset=-1).support
    (-1, 1)
    """
    if isinstance(spec, Scheme):
        if param is not None:
            raise InputError(f"{spec.name} is a single scheme; param= applies only to families")
        return spec
    if isinstance(spec, Family):
        if param is None:
            raise InputError(f"{spec.name} is a family in {spec.param}: give param= (e.g. param=\"1/32\")")
        return spec.at(as_rational(param, f"param ({spec.param})"))
    if isinstance(spec, str):
        return resolve(spec, param, offset, need_scheme=True, flag="param=")
    if param is not None:
        raise InputError("param= applies to a registry family, not to a raw mask")
    return Scheme.from_mask(as_mask(spec), offset, name="user")


def family(spec, a1=None, offset: int = 0) -> Family:
    """A one-parameter family ``a_t = a0 + t a1``: a registry name (``"clly:4"``,
    ``"dfh-tension"``, ``"dgl"``) or two masks (see also :meth:`Family.from_masks`).

    >>> import subdivcert as sc
    >>> sc.family("dgl").param
    'w'
    >>> sc.family("1/4,3/4,3/4,1/4", "1,-1,-1,1", offset=-2).at("1/16").name
    'user@t=1/16'
    """
    if isinstance(spec, Family):
        return spec
    if a1 is not None:
        return Family.from_masks(as_mask(spec, "a0"), as_mask(a1, "a1"), offset)
    if not isinstance(spec, str):
        raise InputError("give a registry family name, or two masks a0, a1")
    obj = resolve(spec, None, 0, need_scheme=False, flag="param=")
    if not isinstance(obj, Family):
        raise InputError(f"{spec} is a single scheme, not a family (see `subdivcert list`)")
    return obj


_family_of = family  # omega_range's argument is named `family`


def _scheme_of(s) -> Scheme:
    s = scheme(s) if not isinstance(s, Scheme) else s
    s.check_convergence_conditions()
    return s


def _gamma(gamma, what: str = "gamma") -> int:
    if isinstance(gamma, bool) or not isinstance(gamma, int):
        raise InputError(f"{what} must be an integer (got {gamma!r})")
    if gamma < 0:
        raise InputError(f"{what} must be >= 0 (got {gamma})")
    return gamma


def certify_smoothness(scheme, gamma=None, ell_max: int = 16, _flag: str = "ell_max") -> Smoothness:
    """Certify C^gamma by an exact ``N_ell(b_gamma) < 1`` with the smallest
    ``ell <= ell_max`` (Dyn 1992 Thm 3.4).  With ``gamma=None``, every gamma from 0
    up to the first one not certified (the largest certified is ``.gamma``).

    The test is sufficient only: "not certified" means unknown, not "not C^gamma".

    >>> import subdivcert as sc
    >>> r = sc.certify_smoothness("dfh")
    >>> r
    Smoothness(dfh is C^2: N_2(b_2) = 117/128 < 1)
    >>> r.norm, r.ell
    (Fraction(117, 128), 2)
    >>> sc.certify_smoothness("dfh", gamma=3, ell_max=4).certified
    False
    """
    from .. import smoothness
    from ..reproduction import analyze_properties

    from .. import norms

    check_ell(ell_max, "ell_max")
    s = _scheme_of(scheme)
    props = analyze_properties(s)
    k = props["factor_order"]
    if gamma is None and k > 0:
        # before any work: the certified-enclosure pass over the shortest b_gamma (gamma = k - 1) must fit at
        # ell_max, or no gamma can reach it (each gamma tries l = 1..ell_max, enclosure first)
        bk = s.difference(k - 1)
        est = lambda l: norms.estimate_bytes(bk, l, False)  # noqa: E731
        if est(ell_max) > norms.DEFAULT_MEMORY_LIMIT:
            fits = max((l for l in range(1, ell_max) if est(l) <= norms.DEFAULT_MEMORY_LIMIT), default=0)
            raise norms.NormTooLarge(f"{_flag} {ell_max}: N_{ell_max}(b_{k - 1}) needs about {est(ell_max) / 2 ** 30:.1f} GiB, "
                                     f"the limit is {norms.DEFAULT_MEMORY_LIMIT / 2 ** 30:.1f} GiB: use {_flag} {fits} or less")
    if gamma is None:
        gammas = range(0, props["factor_order"])
    else:
        gammas = [_gamma(gamma)]
        s.difference(gamma)  # SchemeError when (1+z)^(gamma+1) does not divide a
    tries, best = [], None
    for g in gammas:
        try:
            cert = smoothness.certify(s, g, ell_max)
        except norms.NormTooLarge as e:  # refused midway: what was proved before travels with the refusal
            e.proved = tuple(tries)  # the GammaTry rows certified so far (the CLI prints them)
            raise
        if cert is None:
            tries.append(GammaTry(g, False))
            break
        best = cert
        tries.append(GammaTry(g, True, cert.ell, cert.norm))
    return Smoothness(s, None if best is None else best.gamma, None if best is None else best.ell,
                      None if best is None else best.norm, ell_max, tuple(tries), props, best)


def norm(scheme, gamma: int, ell: int, exact: bool = False) -> Norm:
    """``N_ell(b_gamma)``: a certified enclosure (float64 with a proved error bound,
    a fixed-point tier where that is too wide) or, with ``exact=True``, the rational.

    >>> import subdivcert as sc
    >>> sc.norm("dfh", 2, 2, exact=True)    # DFH §3: 117/128
    Norm(N_2(b_2) of dfh = 117/128 (exact))
    >>> sc.norm("dfh", 2, 2).less_than_one
    True
    """
    from .. import norms

    _gamma(gamma)
    check_ell(ell, "ell")
    s = _scheme_of(scheme)
    b = s.difference(gamma)
    check_norm_size(b, ell, exact)
    if exact:
        j, v = norms.argmax_class_exact(b, ell)
        return Norm(s, gamma, ell, "exact", "exact", v, v, v, v < 1, j)
    enc = norms.norm_enclosure(b, ell)
    tier = "float64"
    if enc.hi - enc.lo > REL_WIDTH * max(enc.hi, Fraction(1, 10 ** 300)) and hasattr(norms, "norm_enclosure_fixed"):
        # float64's proved bound is too wide (cancellation): the fixed-point tier, intersected
        f = norms.norm_enclosure_fixed(b, ell)
        enc = norms.Enclosure(max(enc.lo, f.lo), min(enc.hi, f.hi), f.argmax)
        tier = "fixed-point"
    return Norm(s, gamma, ell, "enclosure", tier, None, enc.lo, enc.hi, enc.less_than_one(), enc.argmax)


def _window(window):
    if window is None:
        return None
    if isinstance(window, str):
        from ..inputs import parse_window

        return parse_window(window)
    try:
        a, b = window
    except (TypeError, ValueError):
        raise InputError(f"window {window!r}: expected a pair (a, b) of exact rationals") from None
    a, b = as_rational(a, "window end"), as_rational(b, "window end")
    if not a < b:
        raise InputError(f"empty window [{a}, {b}]: need a < b")
    return a, b


def _range_progress(progress, fam, gamma):
    """``(callback, close)`` for ``omega_range(progress=...)``."""
    if progress is None or progress is False:
        return None, lambda: None
    if callable(progress) and progress is not True:
        return progress, lambda: None
    from ..progress import FractionBar

    bar = FractionBar(f"{fam.name} C^{gamma}", enabled=True, notebook=True)
    return (lambda ev: bar.update_to(ev.fraction, f"{ev.evals}/{ev.max_evals} evaluations")), bar.close


def omega_range(family, gamma: int, ell: int = 13, window=None, jobs=None, executor=None, progress=False,
                max_evals=None) -> Range:
    """The parameters ``t`` of ``family`` (in ``window``) where ``N_ell(b_gamma(t)) < 1``
    is proved, hence ``C^gamma``: connected components, each with a whole-interval
    cover and exact or certified ends (the tension engine, ``subdivcert range``).

    ``window``: None (a window proved to contain the whole set), a pair of exact
    rationals, or ``"a,b"``.  ``progress``: True for a tqdm bar (a widget in
    Jupyter), or a callable receiving ``tension.RangeProgress``.  The window is
    certified in ``tension.PIECES`` sub-windows, as by ``subdivcert range``;
    ``jobs=N`` runs them in N local processes, ``executor=`` on any
    ``concurrent.futures`` executor (or ``tension.dask_executor(address)``).  The
    result does not depend on either.  ``max_evals``: the engine's evaluation
    budget per piece (default ``tension.MAX_EVALS``).

    >>> import subdivcert as sc
    >>> r = sc.omega_range("dfh-tension", gamma=2, ell=2)
    >>> r
    Range(dfh-tension C^2 (ell 2): w in (0, 0.01811862178478…))
    >>> print(r.components[0].upper.text())
    0.0181186217847897… (algebraic, degree 2, id 39eec13d)
    >>> r.components[0].upper.to_sympy()
    -1/80 + sqrt(6)/80
    >>> print(r.components[0].lower.text())
    open at 0
    """
    from .. import tension

    fam = family if isinstance(family, Family) else _family_of(family)
    fam.check_convergence_conditions()
    _gamma(gamma)
    check_ell(ell, "ell")
    window = _window(window)
    pts = fam.divisibility_points(gamma)
    if pts is not None:
        if not pts:
            raise InputError(f"no {fam.param} makes (1+z)^{gamma + 1} divide a_{fam.param} of {fam.name}: C^{gamma} is impossible")
        if window is not None and not any(window[0] <= t <= window[1] for t in pts):
            raise InputError(f"window [{window[0]}, {window[1]}] contains no admissible point: (1+z)^{gamma + 1} divides "
                             f"a_{fam.param} only at {fam.param} = {', '.join(map(str, pts))}")
    check_norm_size(fam.a0 if pts is not None else fam.difference(gamma)[0], ell, False)
    if pts is None:  # the engine stores b0 + t b1 (the union of both supports) as degree-l polynomials in t
        check_range_size(*fam.difference(gamma), ell)
    if window is None and pts is None:
        window = tension.default_window(fam, gamma, ell)
    elif window is not None and pts is None:
        # the set lies in the proved enclosure [-R, R] (tension.default_window: N_l >= 1 outside, Cauchy bound);
        # the float search cannot evaluate at |t| ~ 1e400, so the window is clipped to it, and says so
        R = tension.default_window(fam, gamma, ell)
        clipped = (max(window[0], R[0]), min(window[1], R[1]))
        if not clipped[0] < clipped[1]:
            raise InputError(f"window [{fmt_decimal(window[0], 6)}, {fmt_decimal(window[1], 6)}] contains no admissible point: "
                             f"N_{ell}(b_{gamma}) >= 1 outside [{R[0]}, {R[1]}] (Cauchy bound, tension.default_window)")
        if clipped != window:
            import sys as _sys

            print(f"note: window clipped to [{clipped[0]}, {clipped[1]}], which contains every admissible {fam.param} "
                  f"(N_{ell} >= 1 outside it: Cauchy bound); the certificate covers the clipped window", file=_sys.stderr)
            window = clipped
    kwargs = {}
    if max_evals is not None:
        kwargs["max_evals"] = int(max_evals)
    if jobs is not None and (isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1):
        raise InputError(f"jobs must be an integer >= 1 (got {jobs!r})")
    if pts is None:
        # always the same split (tension.PIECES sub-windows): the result does not depend on jobs/executor,
        # and equals `subdivcert range`'s
        kwargs["pieces"] = tension.PIECES
    own = None
    if executor is None and jobs is not None and jobs > 1 and pts is None:
        from concurrent.futures import ProcessPoolExecutor

        from ..workers import pool_initializer

        executor = own = ProcessPoolExecutor(jobs, initializer=pool_initializer)
    cb, close = _range_progress(progress, fam, gamma)
    try:
        res = tension.certify_range(fam, gamma, ell, window, progress=cb, executor=executor, **kwargs)
    finally:
        close()
        if own is not None:
            own.shutdown(wait=True, cancel_futures=True)
    return Range.from_engine(fam, res, window)


def holder(scheme, progress=False, max_vertices=None) -> Holder:
    """Certified lower and upper bounds of the Hölder exponent
    ``alpha = sup{s : phi in C^s}`` (lower: Rioul 1992 / Dyn-Levin 2002 from norms;
    upper: Daubechies-Lagarias 1992 from spectral radii; the invariant polytope of
    Guglielmi-Protasov with exact rational witnesses, :mod:`subdivcert.regularity`), exact where
    they meet.  ``max_vertices``: the polytope search's budget (a count, never a time).

    >>> import subdivcert as sc
    >>> h = sc.holder("chaikin")
    >>> h
    Holder(chaikin: 2 <= alpha <= 2, alpha = 2)
    >>> h.lower, h.upper
    (Fraction(2, 1), Fraction(2, 1))
    """
    from ..holder import holder_bounds

    s = _scheme_of(scheme)
    tick, close = None, lambda: None
    if progress is True:
        from ..progress import bar

        b = bar(desc=f"holder {s.name}", unit="step", enabled=True, notebook=True)
        tick = lambda stage: (b.set_description_str(f"holder {s.name}: {stage}", refresh=False), b.update())  # noqa: E731
        close = b.close
    elif callable(progress):
        tick = progress
    try:
        res = holder_bounds(s, progress=tick, max_vertices=max_vertices)
    finally:
        close()
    return Holder(s, None if res.lower is None else res.lower.value, None if res.upper is None else res.upper.value,
                  res.exact, res)


def check(target, progress=False) -> CheckReport:
    """Re-prove certificates with the independent checker (standard library only,
    no code shared with the fast path).  ``target``: a result of this API (its
    certificate), a certificate dict, a certificate file, or a directory (every
    certificate under it).

    >>> import subdivcert as sc
    >>> rep = sc.check(sc.certify_smoothness("dfh"))
    >>> rep.ok, rep
    (True, CheckReport(1 re-proved, 0 not re-proved))
    >>> print(rep.items[0].claim)
    dfh is C^2: N_2(b_2) = 117/128 < 1
    """
    from ..checker import check_certificate, check_file

    if hasattr(target, "certificate") and callable(target.certificate):
        return _report([("<" + type(target).__name__ + ">", check_certificate(target.certificate()))])
    if isinstance(target, dict):
        return _report([("<dict>", check_certificate(target))])
    p = Path(target)
    if p.is_dir():
        from ..checker import tree
        from ..checker.core import FORMAT
        from ..checker.kinds import KINDS

        rep = tree.account(p, FORMAT, KINDS)  # every certificate of the tree (the accounting is `check --all`'s)
        paths = list(rep.certificates)
    elif p.exists():
        paths = [p]
    else:
        raise InputError(f"cannot read {target}: no such file or directory")
    if not paths:
        raise InputError(f"{target}: no certificate files under it")
    from ..progress import bar

    out = []
    with bar(total=len(paths), desc="check", unit="file", enabled=True if progress is True else False, notebook=True) as b:
        for q in paths:
            out.append((str(q), check_file(q)))
            b.update()
    return _report(out)


def _report(pairs) -> CheckReport:
    return CheckReport(tuple(CheckItem(src, r.ok, r.kind, r.claim, tuple(r.reasons), tuple(r.hypotheses)) for src, r in pairs))
