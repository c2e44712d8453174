#!/usr/bin/env python3
"""The engine's extensions against clingo's answer sets, on seeded random
theories: nmr_eval --all lists the extensions, scripts/rules_to_asp.pl
writes the same theory as an answer-set program, clingo enumerates its
answer sets, and the two sets of literal sets must be equal. Also checks
the encoding the extensions benchmark gives clingo.

usage: asp_differential_test.py NMR_EVAL SOURCE_DIR

Exits 77 (skipped) when clingo or swipl is missing.
"""
import json
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

SEED = 20261218
THEORIES = 60
OBJECTS = ["o1", "o2"]


def literal(rng, atoms, unary, var):
    """A literal of a random atom: p<i>, or p<i>(X) / p<i>(o) when unary."""
    i = rng.randrange(atoms)
    sign = "~" if rng.random() < 0.5 else ""
    if i in unary:
        arg = var if var else rng.choice(OBJECTS)
        return "%sp%d(%s)" % (sign, i, arg)
    return "%sp%d" % (sign, i)


def theory(rng):
    """A random theory: chained W rules, opposite defaults, constraints; some
    atoms unary, their rules written with a variable."""
    atoms = rng.randint(2, 7)
    unary = {i for i in range(atoms) if rng.random() < 0.3}
    lines = []
    for i in range(rng.randint(1, 8)):
        var = "X" if unary and rng.random() < 0.5 else None
        body = []
        for _ in range(rng.randint(1, 2)):
            body.append(literal(rng, atoms, unary, var))
        if var and not any("(X)" in b for b in body):
            body.append("p%d(X)" % rng.choice(sorted(unary)))
        head = ("false" if rng.random() < 0.15
                else literal(rng, atoms, unary, var))
        lines.append("w%d :: %s -> %s." % (i, ", ".join(body), head))
    for i in range(rng.randint(1, 6)):
        var = "X" if unary and rng.random() < 0.5 else None
        cons = literal(rng, atoms, unary, var)
        pre = "true"
        if var:
            pre = "p%d(X)" % rng.choice(sorted(unary))
        elif rng.random() < 0.4:
            pre = literal(rng, atoms, unary, None)
        lines.append("d%d :: %s :> %s." % (i, pre, cons))
        if rng.random() < 0.6:
            other = cons[1:] if cons.startswith("~") else "~" + cons
            lines.append("e%d :: %s :> %s." % (i, pre, other))
    observed = set()
    for _ in range(rng.randint(0, 3)):
        observed.add(literal(rng, atoms, unary, None))
    return "\n".join(lines) + "\n", sorted(observed)


def engine_extensions(nmr_eval, nmr_dir, rules, obs):
    done = subprocess.run([nmr_eval, "--nmr-dir", nmr_dir, "--all", "--json",
                           "--max", "100000", "--obs", obs, rules],
                          capture_output=True, text=True, timeout=300)
    if done.returncode not in (0, 3):
        raise RuntimeError("nmr_eval failed (%d): %s" %
                           (done.returncode, done.stderr))
    report = json.loads(done.stdout)
    if report["inconsistent"]:
        return set()
    return {frozenset(e["literals"]) for e in report["extensions"]}


def answer_sets(source, rules, obs):
    program = subprocess.run(
        ["swipl", os.path.join(source, "scripts", "rules_to_asp.pl"),
         "--obs", obs, rules], capture_output=True, text=True, timeout=300)
    if program.returncode != 0:
        raise RuntimeError("rules_to_asp failed: " + program.stderr)
    names = dict(re.findall(r"^% lit (\d+) (.*)$", program.stdout, re.M))
    solved = subprocess.run(["clingo", "0", "-"], input=program.stdout,
                            capture_output=True, text=True, timeout=300)
    sets = set()
    lines = solved.stdout.splitlines()
    for k, line in enumerate(lines):
        if line.startswith("Answer:"):
            ids = re.findall(r"h\((\d+)\)", lines[k + 1])
            sets.add(frozenset(names[i] for i in ids))
    if "SATISFIABLE" not in solved.stdout:
        raise RuntimeError("clingo gave no verdict: " + solved.stdout +
                           solved.stderr)
    return sets


def main():
    nmr_eval, source = sys.argv[1], sys.argv[2]
    for tool in ("clingo", "swipl"):
        if shutil.which(tool) is None:
            print("SKIPPED: %s is not installed (Debian package %s; "
                  "scripts/install_deps installs it)" %
                  (tool, "gringo" if tool == "clingo" else "swi-prolog-core"))
            return 77
    nmr_dir = os.path.join(source, "rules", "nmr")
    rng = random.Random(SEED)
    failures = 0
    several = 0
    with tempfile.TemporaryDirectory() as tmp:
        for n in range(THEORIES):
            text, observed = theory(rng)
            rules = os.path.join(tmp, "t%d.pl" % n)
            obs = os.path.join(tmp, "t%d.obs" % n)
            with open(rules, "w") as f:
                f.write(text)
            with open(obs, "w") as f:
                f.write("".join(o + "\n" for o in observed))
            mine = engine_extensions(nmr_eval, nmr_dir, rules, obs)
            theirs = answer_sets(source, rules, obs)
            if len(mine) > 1:
                several += 1
            if mine != theirs:
                failures += 1
                print("theory #%d (seed %d) differs:\n%sW_obs: %s" %
                      (n, SEED, text, " ".join(observed)))
                print("engine: %s\nclingo: %s" %
                      (sorted(map(sorted, mine)), sorted(map(sorted, theirs))))
                if failures >= 5:
                    break
    print("checked %d theories against clingo, %d with several extensions, "
          "%d differ" % (THEORIES, several, failures))
    if several < THEORIES // 5:
        print("too few theories with several extensions: the generator "
              "does not exercise the search")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
