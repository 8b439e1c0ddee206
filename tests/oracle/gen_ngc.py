#!/usr/bin/env python3
"""Random RS274/NGC programs for the differential test against rs274 (compare_rs274.py).

Each program mixes what the language offers: numbered, named local and global parameters;
expressions with every operator and function (arguments kept in their domains most of the time,
now and then outside them, so that both interpreters must refuse the same lines); if/elseif/else,
while, do/while and repeat with bounded counts, break and continue; subroutines with arguments
and return values, called before and after their definition text; messages with substitution;
and motions G0 G1 G2 G3 whose words are expressions. Deterministic for a given random.Random.

  python3 gen_ngc.py SEED [COUNT] [DIR]   writes COUNT programs to DIR (default: prints one)
"""

import os
import random
import sys

BINARY = ["+", "-", "*", "/", "MOD", "**", "EQ", "NE", "GT", "GE", "LT", "LE", "AND", "OR", "XOR"]
UNARY = ["ABS", "COS", "SIN", "TAN", "FIX", "FUP", "ROUND", "EXP", "SQRT", "LN", "ACOS", "ASIN"]


class Gen:
    def __init__(self, rng):
        self.r = rng
        self.lines = []
        self.label = 100
        self.locals = ["#<a>", "#<b>"]
        self.globals = ["#<_g1>", "#<_g2>"]
        self.numbered = ["#31", "#32", "#40", "#100"]
        self.subs = []
        self.depth = 0
        self.in_do = 0

    def number(self):
        r = self.r
        k = r.random()
        if k < 0.3:
            return str(r.randint(0, 9))
        if k < 0.6:
            return f"{r.uniform(-50, 50):.3f}"
        if k < 0.8:
            return f"{r.uniform(0, 2):.4f}"
        return str(r.choice([0, 1, 2, 45, 90, 180, 0.5, 10]))

    def param(self):
        return self.r.choice(self.locals + self.globals + self.numbered)

    def expr(self, depth=0):
        r = self.r
        k = r.random()
        if depth > 3 or k < 0.35:
            return self.number() if r.random() < 0.6 else self.param()
        if k < 0.75:
            op = r.choice(BINARY)
            a, b = self.expr(depth + 1), self.expr(depth + 1)
            if op == "/" and r.random() < 0.9:
                b = f"[ABS[{b}] + 1]"
            if op == "MOD" and r.random() < 0.9:
                b = f"[FUP[ABS[{b}]] + 1]"
            if op == "**":
                a = f"ABS[{a}]" if r.random() < 0.9 else a
                b = str(r.randint(0, 3)) if r.random() < 0.9 else b
            return f"[{a} {op} {b}]"
        if k < 0.95:
            f = r.choice(UNARY)
            a = self.expr(depth + 1)
            if f in ("SQRT", "LN") and r.random() < 0.9:
                a = f"[ABS[{a}] + 0.5]"
            if f in ("ACOS", "ASIN") and r.random() < 0.9:
                a = f"[{a} MOD 1]"
            if f == "EXP":
                a = f"[{a} MOD 5]"
            if f == "TAN" and r.random() < 0.95:
                a = f"[{a} MOD 80]"
            return f"{f}[{a}]"
        return f"ATAN[{self.expr(depth + 1)}]/[{self.expr(depth + 1)}]"

    def emit(self, text):
        self.lines.append("  " * self.depth + text)

    def assign(self):
        k = self.r.random()
        if k < 0.2:
            # Two writes on one line: the second reads the value from before the line.
            p, q = self.r.sample(self.numbered, 2)
            self.emit(f"{p} = {self.expr()} {q} = [{p} + 1]")
        else:
            self.emit(f"{self.param()} = {self.expr()}")

    def bounded(self, v):
        """A coordinate from an expression, kept within +-200 (errors of the expression still
        reach both interpreters)."""
        return f"[[{v}] MOD 200]"

    def motion(self):
        r = self.r
        k = r.random()
        x, y, z = (self.bounded(self.expr(2)) for _ in range(3))
        if k < 0.3:
            self.emit(f"G0 X{x} Y{y}")
        elif k < 0.7:
            self.emit(f"G1 X{x} Z{z} F[ABS[{self.expr(3)}] + 100]")
        else:
            # An arc from where the machine is, about a centre 5 ... 25 away, to a point on it.
            rad = f"{r.uniform(5, 25):.3f}"
            ang = r.randint(0, 359)
            g = r.choice(["G2", "G3"])
            self.emit(f"#<_r> = {rad}")
            self.emit(f"#<_cx> = [#<_x> + #<_r>]")
            self.emit(f"#<_cy> = #<_y>")
            self.emit(f"{g} X[#<_cx> + #<_r> * COS[{ang + 180}]] "
                      f"Y[#<_cy> + #<_r> * SIN[{ang + 180}]] I#<_r> J0 F300")

    def message(self):
        r = self.r
        kind = r.choice(["DEBUG", "PRINT", "MSG"])
        self.emit(f"({kind}, value {self.param()} and {self.param()})")

    def block(self, n, loops=True):
        for _ in range(n):
            k = self.r.random()
            if k < 0.35:
                self.assign()
            elif k < 0.65:
                self.motion()
            elif k < 0.72:
                self.message()
            elif loops and self.depth < 3 and k < 0.95:
                self.control()
            elif self.subs and k < 1.0:
                self.call()

    def control(self):
        r = self.r
        self.label += 1
        lab = f"o{self.label}" if r.random() < 0.6 else f"o<l{self.label}>"
        k = r.random()
        if k < 0.35:
            self.emit(f"{lab} if [{self.expr(2)}]")
            self.depth += 1
            self.block(2)
            self.depth -= 1
            if r.random() < 0.5:
                self.emit(f"{lab} elseif [{self.expr(2)}]")
                self.depth += 1
                self.block(2)
                self.depth -= 1
            if r.random() < 0.5:
                self.emit(f"{lab} else")
                self.depth += 1
                self.block(2)
                self.depth -= 1
            self.emit(f"{lab} endif")
        elif k < 0.6:
            counter = f"#<i{self.label}>"
            self.emit(f"{counter} = 0")
            self.emit(f"{lab} while [{counter} LT {r.randint(0, 4)}]")
            self.depth += 1
            self.emit(f"{counter} = [{counter} + 1]")
            # Not inside a do loop: rs274 then ends the do after one pass as soon as a break
            # or continue is anywhere in the inner loop, executed or not (a quirk of its
            # forward search, not the language; HexaMill loops as the manual says).
            if r.random() < 0.3 and not self.in_do:
                # Its own label: rs274 treats a label reused inside its block in ways that
                # depend on which lines it has read (see ngc_runner.cpp, structure()).
                self.label += 1
                self.emit(f"o{self.label} if [{counter} EQ 2]")
                self.emit(f"  {lab} {r.choice(['break', 'continue'])}")
                self.emit(f"o{self.label} endif")
            self.block(2)
            self.depth -= 1
            self.emit(f"{lab} endwhile")
        elif k < 0.8:
            counter = f"#<d{self.label}>"
            self.emit(f"{counter} = 0")
            self.emit(f"{lab} do")
            self.depth += 1
            self.in_do += 1
            self.emit(f"{counter} = [{counter} + 1]")
            self.block(2)
            self.in_do -= 1
            self.depth -= 1
            self.emit(f"{lab} while [{counter} LT {r.randint(1, 3)}]")
        else:
            self.emit(f"{lab} repeat [{r.choice(['0', '1', '2', '3', '2.4', '1.6'])}]")
            self.depth += 1
            self.block(2)
            self.depth -= 1
            self.emit(f"{lab} endrepeat")

    def call(self):
        name, nargs = self.r.choice(self.subs)
        args = " ".join(f"[{self.expr(2)}]" for _ in range(self.r.randint(0, nargs)))
        self.emit(f"{name} call {args}".rstrip())
        if self.r.random() < 0.5:
            self.emit("(PRINT, returned #<_value> #<_value_returned>)")

    def sub(self, i):
        name = f"o<s{i}>" if i % 2 else f"o{9000 + i}"
        nargs = self.r.randint(0, 4)
        lines, depth = self.lines, self.depth
        self.lines, self.depth = [], 0
        self.emit(f"{name} sub")
        self.depth = 1
        self.emit("#<local> = [#1 + #2]")
        self.block(3, loops=True)
        if self.r.random() < 0.3:
            self.emit(f"{name} return [#<local> * 2]")
        self.depth = 0
        self.emit(f"{name} endsub" + (f" [{self.expr(2)}]" if self.r.random() < 0.3 else ""))
        body = self.lines
        self.lines, self.depth = lines, depth
        self.subs.append((name, nargs))
        return body

    def program(self):
        r = self.r
        head = ["G21 G17 G90 G94 G40 G49 G54", "F500"]
        for p in self.locals + self.globals + self.numbered:
            head.append(f"{p} = {self.number()}")
        defs = [line for i in range(r.randint(0, 3)) for line in self.sub(i)]
        self.block(r.randint(6, 14))
        return "\n".join(head + defs + self.lines + ["M2", ""])


def program(rng):
    return Gen(rng).program()


def main():
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 0
    folder = sys.argv[3] if len(sys.argv) > 3 else None
    rng = random.Random(seed)
    if not count:
        sys.stdout.write(program(rng))
        return
    os.makedirs(folder, exist_ok=True)
    for i in range(count):
        with open(os.path.join(folder, f"random_{seed}_{i:04d}.ngc"), "w") as f:
            f.write(program(rng))


if __name__ == "__main__":
    main()
