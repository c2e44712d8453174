#!/usr/bin/python3
"""The skill layer's topics are named as the nodes use them: relative.

  topic_names_test.py SOURCE_DIR

The nodes subscribe and publish `skill_layer/...` relative to their
namespace (doc/fleet.md), so that a vehicle launched in /auv1 uses
/auv1/skill_layer/status. The configuration files, the launch files and
the prose of README.md and doc/*.md must not name them `/skill_layer/...`,
which is the name in the root namespace only. A name with its namespace
(`/auv1/skill_layer/status`) and commands in fenced code blocks (typed in
the root namespace) are fine. Prints each offending line as FILE:LINE: ...
and exits 1 if there is any.
"""

import os
import re
import sys
import unittest

# "/skill_layer/" not preceded by a namespace's name.
ABSOLUTE = re.compile(r"(?<![\w$)}])/skill_layer/")


def files(root):
    found = [os.path.join(root, "README.md")]
    for folder, suffixes in (("doc", (".md",)),
                             ("config", (".yaml", ".yml")),
                             ("launch", (".launch", ".xml"))):
        for dirpath, _, names in os.walk(os.path.join(root, folder)):
            found += [os.path.join(dirpath, n) for n in sorted(names)
                      if n.endswith(suffixes)]
    return found


def prose_lines(path, text):
    """(number, line) of the lines to check: all of them outside Markdown's
    fenced code blocks."""
    fence = None
    markdown = path.endswith(".md")
    for number, line in enumerate(text.split("\n"), start=1):
        stripped = line.lstrip()
        if markdown and fence:
            if stripped.startswith(fence):
                fence = None
            continue
        if markdown and stripped[:3] in ("```", "~~~"):
            fence = stripped[:3]
            continue
        yield number, line


def absolute_names(root):
    found = []
    for path in files(root):
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for number, line in prose_lines(path, text):
            if ABSOLUTE.search(line):
                found.append("%s:%d: %s" % (os.path.relpath(path, root),
                                            number, line.strip()))
    return found


class TopicNamesTest(unittest.TestCase):
    def test_pattern(self):
        self.assertTrue(ABSOLUTE.search("published on /skill_layer/data."))
        self.assertFalse(ABSOLUTE.search("is /auv1/skill_layer/status"))
        self.assertFalse(ABSOLUTE.search("published on skill_layer/data"))
        self.assertFalse(ABSOLUTE.search("$(arg ns)/skill_layer/data"))

    def test_shipped_files(self):
        found = absolute_names(ROOT)
        self.assertEqual(found, [], "skill-layer topics named absolutely:\n"
                         + "\n".join(found))


if __name__ == "__main__":
    ROOT = sys.argv[1]
    unittest.main(argv=sys.argv[:1])
