#!/usr/bin/python3
"""Every relative link of README.md and doc/*.md resolves.

  links_test.py SOURCE_DIR

A link [text](target) or ![alt](target) whose target is not a URL must name
a file or folder that exists, relative to the page; a `#anchor` (alone or
after a Markdown file) must be the anchor of a heading of that page, made
as GitHub makes it (lower case, punctuation but `-` and `_` dropped, spaces
to `-`, `-N` for the N-th repeat). Prints each broken link as
PAGE:LINE: ... and exits 1 if there is any.
"""

import os
import re
import sys
import unittest

LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")


def pages(root):
    found = [os.path.join(root, "README.md")]
    doc = os.path.join(root, "doc")
    for dirpath, _, files in os.walk(doc):
        found += [os.path.join(dirpath, f) for f in sorted(files)
                  if f.endswith(".md")]
    return found


def lines_outside_code(text):
    """(line number, line) of the lines outside fenced code blocks."""
    fence = None
    for number, line in enumerate(text.split("\n"), start=1):
        stripped = line.lstrip()
        if fence:
            if stripped.startswith(fence):
                fence = None
            continue
        if stripped.startswith("```") or stripped.startswith("~~~"):
            fence = stripped[:3]
            continue
        yield number, line


def slug(heading):
    text = re.sub(r"`([^`]*)`", r"\1", heading)
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = text.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    seen = {}
    result = set()
    for _, line in lines_outside_code(text):
        match = HEADING.match(line)
        if not match:
            continue
        base = slug(match.group(2))
        count = seen.get(base, 0)
        seen[base] = count + 1
        result.add(base if count == 0 else f"{base}-{count}")
    return result


def broken_links(root):
    problems = []
    for page in pages(root):
        with open(page, encoding="utf-8") as f:
            text = f.read()
        rel_page = os.path.relpath(page, root)
        for number, line in lines_outside_code(text):
            # Inline code spans are not links.
            line = re.sub(r"`[^`]*`", "", line)
            for match in LINK.finditer(line):
                target = match.group(1)
                if re.match(r"^[a-z][a-z0-9+.-]*:", target):
                    continue  # a URL (http:, mailto:, ...)
                path, _, anchor = target.partition("#")
                resolved = (os.path.normpath(
                    os.path.join(os.path.dirname(page), path))
                            if path else page)
                where = f"{rel_page}:{number}"
                if not os.path.exists(resolved):
                    problems.append(f"{where}: {target}: no such file "
                                    f"{os.path.relpath(resolved, root)}")
                    continue
                if anchor and resolved.endswith(".md"):
                    if anchor not in anchors(resolved):
                        problems.append(
                            f"{where}: {target}: no heading with anchor "
                            f"#{anchor} in {os.path.relpath(resolved, root)}")
    return problems


class SlugTest(unittest.TestCase):
    def test_github_rules(self):
        self.assertEqual(slug("nmr_eval, the theory evaluator"),
                         "nmr_eval-the-theory-evaluator")
        self.assertEqual(slug("Mission files (`config/missions/*.yaml`)"),
                         "mission-files-configmissionsyaml")
        self.assertEqual(slug("From observations to W_obs"),
                         "from-observations-to-w_obs")


class BrokenLinkTest(unittest.TestCase):
    def test_finds_a_missing_file_and_anchor(self):
        import tempfile
        with tempfile.TemporaryDirectory() as root:
            os.mkdir(os.path.join(root, "doc"))
            with open(os.path.join(root, "README.md"), "w") as f:
                f.write("# Top\n[a](doc/page.md#there)\n[b](doc/none.md)\n"
                        "```\n[c](not/checked.md)\n```\n[d](#top)\n")
            with open(os.path.join(root, "doc", "page.md"), "w") as f:
                f.write("# Page\n## Here\n")
            problems = broken_links(root)
            self.assertEqual(len(problems), 2, problems)
            self.assertIn("README.md:2: doc/page.md#there", problems[0])
            self.assertIn("README.md:3: doc/none.md: no such file", problems[1])


def main():
    root = os.path.abspath(sys.argv.pop(1))
    problems = broken_links(root)
    for problem in problems:
        print(problem)
    if problems:
        print(f"{len(problems)} broken links")
    tests = unittest.main(verbosity=1, exit=False)
    return 1 if problems or not tests.result.wasSuccessful() else 0


if __name__ == "__main__":
    sys.exit(main())
