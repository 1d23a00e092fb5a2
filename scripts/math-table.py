#!/usr/bin/env python3
"""Tables and test data for rec-lambda's own `exp`, `cos` and `ln` (crates/core/src/math/).

    python3 scripts/math-table.py tables    # writes math/exp_table.rs and math/cos_tables.rs
    python3 scripts/math-table.py check     # those two files are what `tables` writes
    python3 scripts/math-table.py csv       # crates/core/tests/data/math-bits.csv, anew
    python3 scripts/math-table.py accuracy FILE  # ulp errors over tests/math.rs's sample

Needs mpmath (`python3 -m venv /tmp/mp && /tmp/mp/bin/pip install mpmath`).

`tables` computes every constant of the math module that is not copied from a
published source, and writes them to the two generated files (marked so in
their first line; never edit them by hand): the 2^(k/128) table of exp (in the layout of ARM optimized-routines'
`__exp_data.tab`, checked here against entries of that table), the
cos(k/128), sin(k/128) double-double table of cos, the pieces of pi/2, the bits
of 2/pi for the large-argument reduction and the Taylor coefficients of the
accurate path. Numbers are rounded to binary64 by `to_double`, which rounds the
exact binary value of an mpmath number to nearest, ties to even (mpmath's own
`float()` truncates).

`csv` writes `function,input,output,reference`: bits in hex, the reference
being the correctly rounded result, from mpmath at 2,200 bits (enough for the
argument reduction of cos at 2^1024). The `output` column is left empty; it is
our implementation's result, filled in on purpose by
`REC_LAMBDA_BLESS_MATH=1 cargo test -p rec-lambda --test math`, which also checks
that every output is within 1 ulp of its reference. Rerunning `csv` therefore
starts the guard anew; do it only when the argument list changes.
"""

import math
import os
import random
import re
import struct
import sys

from mpmath import mp, mpf

mp.prec = 2200

HERE = os.path.dirname(os.path.abspath(__file__))
MATH_DIR = os.path.join(HERE, "..", "crates", "core", "src", "math")
EXP_TABLE_RS = os.path.join(MATH_DIR, "exp_table.rs")
COS_TABLES_RS = os.path.join(MATH_DIR, "cos_tables.rs")
CSV = os.path.join(HERE, "..", "crates", "core", "tests", "data", "math-bits.csv")


def bits(d: float) -> int:
    return struct.unpack("<Q", struct.pack("<d", d))[0]


def from_bits(b: int) -> float:
    return struct.unpack("<d", struct.pack("<Q", b))[0]


def to_double(v) -> float:
    """The binary64 nearest to the mpmath number v, ties to even, with
    gradual underflow and overflow to infinity."""
    v = mpf(v)
    if v == 0:
        return 0.0
    sign = -1.0 if v < 0 else 1.0
    man, exp = abs(v).man_exp  # |v| = man * 2^exp exactly
    e = man.bit_length() - 1 + exp  # floor(log2 |v|)
    q = max(e - 52, -1074)  # the quantum of binary64 at |v|
    if exp >= q:
        n = man << (exp - q)
    else:
        shift = q - exp
        n = man >> shift
        rem = man - (n << shift)
        half = 1 << (shift - 1)
        if rem > half or (rem == half and n & 1):
            n += 1
    if n.bit_length() + q > 1024:
        return sign * math.inf
    return sign * math.ldexp(n, q)


def truncate(v, nbits: int) -> float:
    """v (in [1, 2) times a power of two) cut to its first nbits bits."""
    man, exp = mpf(v).man_exp
    drop = man.bit_length() - nbits
    if drop > 0:
        man >>= drop
        exp += drop
    return math.ldexp(man, exp)


def dd(v):
    hi = to_double(v)
    return hi, to_double(v - hi)


def hexbits(d: float) -> str:
    return f"0x{bits(d):016x}"


# ---- the tables -------------------------------------------------------------

# Entries of ARM optimized-routines math/exp_data.c, __exp_data.tab (N = 128),
# as (tab[2k], tab[2k+1]): the generated table must reproduce them.
ARM_EXP_TAB = {
    0: (0x0, 0x3FF0000000000000),
    1: (0x3C9B3B4F1A88BF6E, 0x3FEFF63DA9FB3335),
    2: (0xBC7160139CD8DC5D, 0x3FEFEC9A3E778061),
    3: (0xBC905E7A108766D1, 0x3FEFE315E86E7F85),
    8: (0x3C979AA65D837B6D, 0x3FEFB5586CF9890F),
    16: (0xBC801B15EAA59348, 0x3FEF72B83C7D517B),
    32: (0x3C834D754DB0ABB6, 0x3FEF06FE0A31B715),
}

EXP_N = 128
SINCOS_STEPS = 128  # table points k/128
# k <= round(128 * (pi/4 + eps)) = 101 after the reduction by pi/2, and
# k <= 512 on cos's near path (|x| < 4), which does without it.
SINCOS_LAST = 512


def exp_table():
    tab = []
    for k in range(EXP_N):
        v = mp.mpf(2) ** (mpf(k) / EXP_N)
        h = to_double(v)
        t = to_double(v / h - 1)
        tab.append(bits(t))
        tab.append((bits(h) - (k << 52) // EXP_N) % (1 << 64))
    for k, (t, s) in ARM_EXP_TAB.items():
        assert (tab[2 * k], tab[2 * k + 1]) == (t, s), f"exp table entry {k} differs from ARM's"
    return tab


def sincos_table():
    rows = []
    for k in range(SINCOS_LAST + 1):
        a = mpf(k) / SINCOS_STEPS
        ch, cl = dd(mp.cos(a))
        sh, sl = dd(mp.sin(a))
        rows.append((ch, cl, sh, sl))
    return rows


def pio2_pieces():
    """pi/2 = P1 + P2 + P3 + P4 (+ about 2^-152): three 33-bit pieces, so that
    n * Pi is exact for n < 2^20, and a 53-bit tail."""
    rest = mp.pi / 2
    pieces = []
    for _ in range(3):
        p = truncate(rest, 33)
        pieces.append(p)
        rest -= p
    pieces.append(to_double(rest))
    rest -= pieces[-1]
    assert abs(rest) < mpf(2) ** -150, rest
    return pieces


def two_over_pi_words(count: int):
    """Word j holds the bits 64j+1 ..= 64j+64 of 2/pi after the binary point."""
    x = 2 / mp.pi
    words = []
    for j in range(count):
        w = int(mp.floor(x * mpf(2) ** (64 * (j + 1)))) % (1 << 64)
        words.append(w)
    return words


GENERATED_HEADER = [
    "// @generated by `python3 scripts/math-table.py tables`: do not edit by hand.",
    "// `python3 scripts/math-table.py check` checks that this file is what the script writes.",
]


def exp_table_text() -> str:
    """crates/core/src/math/exp_table.rs: the table of `exp`."""
    out = list(GENERATED_HEADER)
    out.append("//! The 2^(k/128) table of [`exp`](super::exp::exp).")
    out.append("")
    tab = exp_table()
    out.append("/// 2^(k/128) = H_k (1 + T_k): `EXP_TAB[2k]` = bits of T_k, `EXP_TAB[2k+1]` =")
    out.append("/// bits of H_k minus k << 45 (ARM optimized-routines' `__exp_data.tab` layout).")
    out.append("pub(super) static EXP_TAB: [u64; 256] = [")
    # One entry a line, as rustfmt lays the array out.
    for t in tab:
        out.append(f"    0x{t:016x},")
    out.append("];")
    return "\n".join(out) + "\n"


def cos_tables_text() -> str:
    """crates/core/src/math/cos_tables.rs: the tables and constants of `cos`."""
    out = list(GENERATED_HEADER)
    out.append("//! The tables and constants of [`cos`](super::cos::cos): cos and sin at the")
    out.append("//! table points, the pieces of pi/2, the bits of 2/pi and the Taylor")
    out.append("//! coefficients of the accurate path.")
    out.append("")
    out.append(f"/// cos(k/128) and sin(k/128), k = 0..={SINCOS_LAST}, as double-doubles:")
    out.append("/// `[cos hi, cos lo, sin hi, sin lo]` (bits).")
    out.append(f"pub(super) static SINCOS: [[u64; 4]; {SINCOS_LAST + 1}] = [")
    for ch, cl, sh, sl in sincos_table():
        out.append(f"    [{hexbits(ch)}, {hexbits(cl)}, {hexbits(sh)}, {hexbits(sl)}],")
    out.append("];")
    out.append("")
    p = pio2_pieces()
    out.append("/// pi/2 = P1 + P2 + P3 + P4 + O(2^-152); P1..P3 have 33 bits, so n * Pi is")
    out.append("/// exact for n < 2^20.")
    for i, v in enumerate(p, 1):
        out.append(f"pub(super) const PIO2_{i}: f64 = f64::from_bits({hexbits(v)}); // {v!r}")
    hi, lo = dd(mp.pi / 2)
    out.append("/// pi/2 as a double-double.")
    out.append(f"pub(super) const PIO2_HI: f64 = f64::from_bits({hexbits(hi)});")
    out.append(f"pub(super) const PIO2_LO: f64 = f64::from_bits({hexbits(lo)});")
    out.append("/// 2/pi rounded to nearest.")
    out.append(f"pub(super) const INV_PIO2: f64 = f64::from_bits({hexbits(to_double(2 / mp.pi))});")
    out.append("/// pi/4 rounded down: |x| <= PIO4 needs no reduction.")
    pio4 = to_double(mp.pi / 4)
    assert pio4 < mp.pi / 4
    out.append(f"pub(super) const PIO4: f64 = f64::from_bits({hexbits(pio4)});")
    out.append("")
    words = two_over_pi_words(20)
    out.append("/// The first 1,280 bits of 2/pi after the binary point, most significant")
    out.append("/// first: word j holds bits 64j+1 ..= 64j+64.")
    out.append("pub(super) static TWO_OVER_PI: [u64; 20] = [")
    for w in words:
        out.append(f"    0x{w:016x},")
    out.append("];")
    out.append("")
    out.append("/// (-1)^i / (2i)! as double-doubles, i = 0..=6: cos t = sum COS_TAYLOR[i] t^(2i).")
    out.append("pub(super) static COS_TAYLOR: [[u64; 2]; 7] = [")
    for i in range(7):
        h, l = dd(mpf(-1) ** i / mp.factorial(2 * i))
        out.append(f"    [{hexbits(h)}, {hexbits(l)}],")
    out.append("];")
    out.append("/// (-1)^i / (2i+1)! as double-doubles, i = 0..=6: sin t = t sum SIN_TAYLOR[i] t^(2i).")
    out.append("pub(super) static SIN_TAYLOR: [[u64; 2]; 7] = [")
    for i in range(7):
        h, l = dd(mpf(-1) ** i / mp.factorial(2 * i + 1))
        out.append(f"    [{hexbits(h)}, {hexbits(l)}],")
    out.append("];")
    return "\n".join(out) + "\n"


def generated_files():
    """Each generated file's path and the text the script writes there."""
    return [(EXP_TABLE_RS, exp_table_text()), (COS_TABLES_RS, cos_tables_text())]


def write_tables() -> int:
    for path, text in generated_files():
        with open(path, "w") as f:
            f.write(text)
        print(f"wrote {os.path.relpath(path)}")
    return 0


def check() -> int:
    stale = []
    for path, text in generated_files():
        try:
            with open(path) as f:
                current = f.read()
        except FileNotFoundError:
            current = None
        if current != text:
            stale.append(os.path.relpath(path))
    if stale:
        print(f"not what `scripts/math-table.py tables` writes: {', '.join(stale)}", file=sys.stderr)
        return 1
    print("the generated tables are up to date")
    return 0


# ---- the test table ---------------------------------------------------------


def neighbours(x: float, n: int = 1):
    """x and the n doubles on each side of it."""
    b = bits(x)
    return [from_bits(b + i) for i in range(-n, n + 1)]


def exp_arguments():
    xs = [0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 2.0, 10.0, -10.0, 100.0, -100.0, 500.0, -500.0]
    xs += [math.ldexp(1, -54), -math.ldexp(1, -54), math.ldexp(1, -55), math.ldexp(1, -53)]
    xs += [5e-324, -5e-324, 2.2250738585072014e-308, 1e-300, -1e-300, 1e-10, -1e-10, 1e-5]
    # the reduction's boundaries: |r| near ln2/256, k at table edges
    xs += [math.log(2) / 256, -math.log(2) / 256, math.log(2), -math.log(2), 0.3, -0.3]
    # policy-like arguments: (q - best)/tau in [-50, 0], theta in [-5, 5]
    xs += [-50.0, -49.99, -37.5, -25.0, -12.345, -5.0, -4.5, -1e-3, 3.3, 4.999, 5.0]
    # fast path edge |x| = 512 and the cold path beyond
    xs += neighbours(512.0) + neighbours(-512.0) + [1023.0, -1023.0, 1024.0, -1024.0]
    # overflow: 709.782712893384 is the largest x with a finite result
    xs += neighbours(709.782712893384, 2) + [709.0, 709.7, 710.0, 1e3, 1e300, 1.7976931348623157e308]
    # normal results' end: exp(x) = 2^-1022 near x = -708.3964
    xs += neighbours(-708.3964185322641, 2) + [-708.0, -708.39]
    # subnormal results and the underflow to 0 near -745.1332
    xs += [-709.0, -710.0, -720.0, -730.0, -740.0, -744.0, -745.0, -745.1]
    xs += neighbours(-745.1332191019411, 2) + [-745.2, -746.0, -1000.0, -1e300]
    xs += [-1.7976931348623157e308, math.inf, -math.inf, math.nan]
    rng = random.Random(20240613)
    xs += [rng.uniform(-745.2, 709.8) for _ in range(120)]
    xs += [rng.uniform(-745.2, -708.4) for _ in range(40)]  # subnormal results
    xs += [rng.uniform(-50.0, 0.0) for _ in range(60)]
    xs += [rng.uniform(-5.0, 5.0) for _ in range(60)]
    xs += [rng.uniform(-1.0, 1.0) * 10.0 ** rng.uniform(-15, 0) for _ in range(40)]
    return xs


def cos_arguments():
    xs = [0.0, -0.0, 5e-324, -5e-324, 1e-300, 1e-20, 1e-8, -1e-8, 1e-5, 0.1, 0.5, 1.0, -1.0]
    xs += neighbours(math.ldexp(1, -27)) + neighbours(math.ldexp(1, -26))
    xs += neighbours(0.7853981633974483, 2)  # pi/4
    xs += neighbours(1 / 128) + neighbours(1 / 256) + neighbours(101 / 128) + neighbours(100.5 / 128)
    # the mountain car: 3 * position, position in [-1.2, 0.6], goal 0.5
    xs += [-3.6, 1.8, 1.5, -1.5, -3.0 * 0.52, -1.2 * 3.0, 0.6 * 3.0, 0.5 * 3.0]
    # doubles nearest to multiples of pi/2, and their neighbours
    for k in [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 100, 1000, 12345, 100000, 666666, 667544]:
        xs += neighbours(to_double(k * mp.pi / 2), 1)
        xs += [-to_double(k * mp.pi / 2)]
    # the medium/large boundary and the large-argument path (Payne-Hanek)
    xs += neighbours(math.ldexp(1, 20)) + [1e6, 1.6e6, 1e7, 1e10, 1e15, math.ldexp(1, 52), math.ldexp(1, 53)]
    xs += [math.ldexp(1, 54), math.ldexp(1, 55), 1e16, 1e19, 1e22, -1e22, 1e50, 1e100, 1e200, 1e300, -1e300]
    xs += [math.ldexp(1, 1023), 1.7976931348623157e308, -1.7976931348623157e308]
    for k in [2**30 + 1, 10**10 + 1, 10**15 + 1, 10**20 + 1, 10**30 + 1, 10**100 + 1]:
        xs += [to_double(k * mp.pi / 2)]
    # the double nearest to a multiple of pi/2 (Muller, Elementary Functions, 11.2)
    xs += [math.ldexp(6381956970095103, 797), -math.ldexp(6381956970095103, 797)]
    # the near path's hard cases (|x| < 4, no reduction): cos x within 3e-6 ulp
    # of a midpoint between two doubles, the closest of 1.2e6 random arguments
    xs += [
        2.626498868011765, 3.3515491923875027, 3.530334543356072, 1.8850197097045789,
        3.1160398134900875, 1.8922809715135207, 1.2115596130638595, 0.946792377110123,
        1.2862680307829166, 0.6319932311928166, 3.7804598675796885, 0.8780611094076726
    ]
    xs += [math.inf, -math.inf, math.nan]
    rng = random.Random(20240614)
    xs += [rng.uniform(-3.6, 1.8) for _ in range(150)]
    xs += [rng.uniform(-1e6, 1e6) for _ in range(40)]
    xs += [math.ldexp(rng.uniform(1, 2), rng.randint(20, 1023)) for _ in range(60)]
    xs += [rng.uniform(-0.8, 0.8) * 10.0 ** rng.uniform(-9, 0) for _ in range(30)]
    return xs


def ln_arguments():
    xs = [1.0, 2.0, 0.5, 10.0, 0.1, 1e-3, math.e, 3.0, 0.75, 1.5, 1.25, 0.9, 1.1]
    # the reduction's edge sqrt(2)/2 (high word 0x3fe6a09e) and 1, neighbours both sides
    xs += neighbours(math.sqrt(0.5), 2) + neighbours(math.sqrt(2.0), 2) + neighbours(1.0, 3)
    xs += [1.0 + 1e-10, 1.0 - 1e-10, 1.0 + 2**-30, 1.0 - 2**-30]
    # subnormal and tiny, huge, and the special values
    xs += [5e-324, 1e-320, 2.2250738585072014e-308, 2.225073858507201e-308, 1e-300, 1e-100]
    xs += [1e100, 1e300, 1.7976931348623157e308, 0.0, -0.0, -1.0, -5e-324, math.inf, -math.inf, math.nan]
    rng = random.Random(20261222)
    # the normal sampler's tail: logarithms of Open01 draws, (0, 1)
    xs += [rng.random() for _ in range(120)]
    xs += [rng.random() * 2.0 ** -rng.randint(1, 52) for _ in range(40)]
    xs += [math.ldexp(rng.uniform(1, 2), rng.randint(-1074, 1023)) for _ in range(60)]
    return xs


def reference(fname: str, x: float) -> float:
    if math.isnan(x):
        return math.nan
    if fname == "exp":
        if x == math.inf:
            return math.inf
        if x == -math.inf:
            return 0.0
        if x > 1000:
            return math.inf
        if x < -1000:
            return 0.0
        return to_double(mp.exp(mpf(x)))
    if fname == "ln":
        if x < 0:
            return math.nan
        if x == 0:
            return -math.inf
        if x == math.inf:
            return math.inf
        return to_double(mp.log(mpf(x)))
    if math.isinf(x):
        return math.nan
    return to_double(mp.cos(mpf(x)))


def nan_bits(d: float) -> str:
    # Python's NaN may carry a sign; the table's reference NaN is the positive
    # quiet one, and the test treats any NaN output as matching it.
    return "0x7ff8000000000000" if math.isnan(d) else hexbits(d)


def write_csv() -> None:
    rows = []
    for fname, xs in (("exp", exp_arguments()), ("cos", cos_arguments()), ("ln", ln_arguments())):
        seen = set()
        for x in xs:
            b = bits(x)
            if b in seen:
                continue
            seen.add(b)
            rows.append(f"{fname},{nan_bits(x)},,{nan_bits(reference(fname, x))}")
    os.makedirs(os.path.dirname(CSV), exist_ok=True)
    with open(CSV, "w") as f:
        f.write("function,input,output,reference\n")
        f.write("\n".join(rows) + "\n")
    print(f"wrote {len(rows)} rows to {os.path.relpath(CSV)}; now fill the output column:")
    print("    REC_LAMBDA_BLESS_MATH=1 cargo test -p rec-lambda --test math")


# ---- the accuracy figures -----------------------------------------------------

SAMPLES = [
    "exp, x in [-50, 0] ((q - best)/tau)",
    "exp, x in [-5, 5] (theta)",
    "exp, x in [-708.4, 709.78] (normal results)",
    "exp, x in [-745.14, -708.39] (subnormal results)",
    "exp, |x| in [2^-60, 1)",
    "cos, 3x for x in [-1.2, 0.6] (the mountain car)",
    "cos, |x| in [2^-30, 2^20)",
    "cos, |x| in [2^20, 2^1023)",
]


def accuracy(path: str) -> int:
    """Errors in ulps of the exact value, of ours and of the platform's, over
    the sample `tests/math.rs`'s ignored `dump_accuracy_sample` writes."""
    import array

    data = array.array("Q")
    with open(path, "rb") as f:
        data.frombytes(f.read())
    stats = {}
    for i in range(0, len(data), 4):
        sample, xb, ours_b, platform_b = data[i : i + 4]
        x = from_bits(xb)
        mp.prec = 1300 if sample == 7 else 200  # |x| < 2^1024 needs ~1100 bits for cos
        exact = mp.cos(mpf(x)) if sample >= 5 else mp.exp(mpf(x))
        rounded = to_double(exact)
        q = -1074 if exact == 0 else max(int(mp.floor(mp.log(abs(exact), 2))) - 52, -1074)
        ulp = mpf(2) ** q
        s = stats.setdefault(sample, {"n": 0, "ours": [0.0, 0, None], "platform": [0.0, 0, None], "differ": 0})
        s["n"] += 1
        s["differ"] += ours_b != platform_b
        for key, b in (("ours", ours_b), ("platform", platform_b)):
            err = float(abs(mpf(from_bits(b)) - exact) / ulp)
            entry = s[key]
            if err > entry[0]:
                entry[0], entry[2] = err, x
            entry[1] += from_bits(b) != rounded
    mp.prec = 2200
    for sample in sorted(stats):
        s = stats[sample]
        n = s["n"]
        print(SAMPLES[sample] + f": {n} arguments")
        for key in ("ours", "platform"):
            err, wrong, worst = s[key]
            print(f"    {key:8} max {err:.4f} ulp (at x = {worst!r}), not correctly rounded: {wrong} ({wrong / n:.4%})")
        print(f"    ours and the platform's differ on {s['differ']}")
    return 0


def main() -> int:
    cmd = sys.argv[1] if len(sys.argv) > 1 else ""
    if cmd == "tables":
        return write_tables()
    if cmd == "check":
        return check()
    if cmd == "csv":
        write_csv()
        return 0
    if cmd == "accuracy" and len(sys.argv) == 3:
        return accuracy(sys.argv[2])
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
