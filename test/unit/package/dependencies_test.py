#!/usr/bin/python3
"""package.xml names what the package uses, and scripts/debian-packages.txt
installs what package.xml names.

  dependencies_test.py SOURCE_DIR

Checked both ways, so that none of the three can drift:
  - every find_package / pkg_check_modules of CMakeLists.txt and cmake/,
    every catkin component, GTest::gtest / GTest::gmock and the rosrun of
    the launch files is a package.xml dependency of the right kind (build
    or test), and every build and test dependency of package.xml is one of
    them;
  - every CATKIN_DEPENDS of catkin_package() is a run dependency, and the
    Eigen that public headers include is exported;
  - every module the Python scripts and tests import (other than the
    standard library's and the package's own) is a run or test
    dependency, and every Python run dependency is imported;
  - every package.xml dependency is the `# key` of a line of
    scripts/debian-packages.txt, and every such key is a dependency.
"""

import os
import re
import sys
import unittest
import xml.etree.ElementTree as ET

ROOT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")

# CMake package (find_package / pkg_check_modules) -> package.xml key;
# None: part of the toolchain, not a package.xml dependency.
CMAKE_KEYS = {"catkin": "catkin", "Eigen3": "eigen", "yaml-cpp": "yaml-cpp",
              "Threads": None, "PkgConfig": "pkg-config",
              "swipl": "swi-prolog", "rostest": "rostest", "Boost": "boost",
              "nlohmann_json": "nlohmann-json-dev"}
# What a target links when it uses the CMake package (a package found and
# never linked is an unused dependency).
CMAKE_USES = {"Eigen3": "Eigen3::", "yaml-cpp": "yaml-cpp)",
              "swipl": "PkgConfig::SWIPL", "Boost": "Boost::"}
# Imported Python module -> package.xml key.
PYTHON_KEYS = {"rospy": "rospy", "rosgraph": "rosgraph", "roslib": "roslib",
               "rostest": "rostest", "roslaunch": "roslaunch",
               "matplotlib": "python3-matplotlib", "rosbag": "rosbag",
               "std_msgs": "std_msgs", "rosgraph_msgs": "rosgraph_msgs",
               "diagnostic_msgs": "diagnostic_msgs"}
# Programs a test runs (package.xml key -> the test that runs it): test
# dependencies that no CMake call names.
TEST_PROGRAMS = {"clingo": "test/unit/reasoning/asp_differential_test.py"}
# Modules of the package itself (scripts/ and the generated messages).
OWN_MODULES = {"nmr_deliberation", "mission_timeline", "plot_mission",
               "links_test", "dependencies_test"}

BUILD_TAGS = ("build_depend", "depend", "buildtool_depend")
RUN_TAGS = ("exec_depend", "depend")
EXPORT_TAGS = ("build_export_depend", "depend")
TEST_TAGS = ("test_depend",)


def read(path):
    with open(os.path.join(ROOT, path), encoding="utf-8") as f:
        return f.read()


def package_xml():
    """{tag: set of keys} of package.xml."""
    deps = {}
    for element in ET.fromstring(read("package.xml")):
        if element.tag.endswith("depend"):
            deps.setdefault(element.tag, set()).add(element.text.strip())
    return deps


def keys(deps, tags):
    return set().union(*(deps.get(tag, set()) for tag in tags))


def cmake_text():
    files = ["CMakeLists.txt"] + sorted(
        os.path.join("cmake", f) for f in os.listdir(os.path.join(ROOT, "cmake"))
        if f.endswith(".cmake"))
    # Comments out: a word in a comment is not a use.
    return "\n".join(re.sub(r"#.*", "", read(f)) for f in files)


def cmake_uses(text):
    """(build keys, test keys, catkin components, CATKIN_DEPENDS,
    DEPENDS of catkin_package, errors): unknown or unused CMake packages
    are errors."""
    errors = []
    build, test = set(), set()
    # find_package inside `if(CATKIN_ENABLE_TESTING` blocks is a test use;
    # the only one here is rostest (cmake/mission.cmake).
    for name in re.findall(r"find_package\(\s*([\w-]+)", text):
        if name not in CMAKE_KEYS:
            errors.append("find_package(%s): no package.xml key known; add "
                          "it to CMAKE_KEYS and package.xml" % name)
        elif CMAKE_KEYS[name]:
            (test if name == "rostest" else build).add(CMAKE_KEYS[name])
        if name in CMAKE_USES and CMAKE_USES[name] not in text:
            errors.append("find_package(%s), but no target links %s: remove "
                          "it, and %s from package.xml" % (
                              name, CMAKE_USES[name], CMAKE_KEYS[name]))
    for block in re.findall(r"pkg_check_modules\(([^)]*)\)", text):
        for name in block.split()[1:]:
            if name in ("REQUIRED", "QUIET", "IMPORTED_TARGET"):
                continue
            if name not in CMAKE_KEYS:
                errors.append("pkg_check_modules %s: no package.xml key "
                              "known" % name)
            else:
                build.add(CMAKE_KEYS[name])
                if CMAKE_USES[name] not in text:
                    errors.append("pkg_check_modules %s, but no target "
                                  "links %s" % (name, CMAKE_USES[name]))
    components = set()
    for block in re.findall(r"find_package\(\s*catkin\s+REQUIRED\s+COMPONENTS"
                            r"([^)]*)\)", text):
        components |= set(block.split())
    if "GTest::gtest" in text or "catkin_add_gtest" in text:
        test.add("gtest")
    if "GTest::gmock" in text:
        test.add("gmock")
    sections, current = {}, None
    for word in re.search(r"catkin_package\(([^)]*)\)", text).group(1).split():
        if word.isupper() and word in ("INCLUDE_DIRS", "LIBRARIES",
                                       "CATKIN_DEPENDS", "DEPENDS",
                                       "CFG_EXTRAS"):
            current = sections.setdefault(word, set())
        elif current is not None:
            current.add(word)
    catkin_depends = sections.get("CATKIN_DEPENDS", set())
    depends = sections.get("DEPENDS", set())
    return build | components, test, catkin_depends, depends, errors


def python_files():
    found = []
    for folder in ("scripts", "test"):
        for dirpath, _, files in os.walk(os.path.join(ROOT, folder)):
            for name in files:
                path = os.path.join(dirpath, name)
                if name.endswith(".py"):
                    found.append(path)
                elif "." not in name:
                    with open(path, "rb") as f:
                        if f.readline().startswith(b"#!/usr/bin/python3"):
                            found.append(path)
    return sorted(found)


def python_imports(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    names = re.findall(r"^\s*(?:import|from)\s+([A-Za-z_][\w]*)", text,
                       re.MULTILINE)
    return set(names)


def debian_keys():
    """{key: [Debian packages]} of the tagged lines of
    scripts/debian-packages.txt."""
    tagged = {}
    for line in read("scripts/debian-packages.txt").splitlines():
        package, _, comment = line.partition("#")
        if package.strip() and comment.strip():
            for key in comment.split():
                tagged.setdefault(key, []).append(package.strip())
    return tagged


class DependenciesTest(unittest.TestCase):
    def setUp(self):
        self.deps = package_xml()
        (self.cmake_build, self.cmake_test, self.catkin_depends,
         self.cmake_depends, errors) = cmake_uses(cmake_text())
        self.assertEqual(errors, [], "CMake packages")

    def test_cmake_and_package_xml_agree(self):
        build = keys(self.deps, BUILD_TAGS)
        self.assertEqual(sorted(self.cmake_build - build), [],
                         "used by CMake, not a build dependency of package.xml")
        self.assertEqual(sorted(build - self.cmake_build), [],
                         "build dependencies of package.xml CMake never finds")
        test = keys(self.deps, TEST_TAGS)
        self.assertEqual(sorted(self.cmake_test - test - build), [],
                         "used by the CMake tests, not a test dependency")
        run_by_tests = {key for key, test_file in TEST_PROGRAMS.items()
                        if key in read(test_file)}
        self.assertEqual(sorted(test - self.cmake_test - run_by_tests), [],
                         "test dependencies of package.xml CMake never uses")

    def test_catkin_package_exports_are_run_and_export_dependencies(self):
        run = keys(self.deps, RUN_TAGS)
        self.assertEqual(sorted(self.catkin_depends - run), [],
                         "CATKIN_DEPENDS without a run dependency")
        exported = keys(self.deps, EXPORT_TAGS)
        headers = []
        for dirpath, _, files in os.walk(os.path.join(ROOT, "include")):
            for name in files:
                with open(os.path.join(dirpath, name), encoding="utf-8") as f:
                    if "#include <Eigen/" in f.read():
                        headers.append(name)
        if headers:
            self.assertIn("eigen", exported,
                          "%s include Eigen: eigen must be a "
                          "build_export_depend" % ", ".join(sorted(headers)))
            self.assertIn("EIGEN3", self.cmake_depends,
                          "catkin_package(DEPENDS) must export EIGEN3")

    def test_python_imports_are_dependencies(self):
        run_or_test = keys(self.deps, RUN_TAGS + TEST_TAGS)
        stdlib = set(sys.stdlib_module_names)
        used = set()
        for path in python_files():
            for module in python_imports(path) - stdlib - OWN_MODULES:
                where = os.path.relpath(path, ROOT)
                self.assertIn(module, PYTHON_KEYS,
                              "%s imports %s: add it to PYTHON_KEYS and to "
                              "package.xml" % (where, module))
                self.assertIn(PYTHON_KEYS[module], run_or_test,
                              "%s imports %s, which package.xml does not "
                              "name (%s)" % (where, module,
                                             PYTHON_KEYS[module]))
                used.add(PYTHON_KEYS[module])
        python_run = {key for key in keys(self.deps, RUN_TAGS)
                      if key in PYTHON_KEYS.values()}
        self.assertEqual(sorted(python_run - used), [],
                         "Python run dependencies no script imports")

    def test_launch_files_rosrun_needs_rosbash(self):
        launch = os.path.join(ROOT, "launch")
        uses = [f for f in sorted(os.listdir(launch))
                if "rosrun " in read(os.path.join("launch", f))]
        if uses:
            self.assertIn("rosbash", keys(self.deps, RUN_TAGS),
                          "%s run rosrun" % ", ".join(uses))

    def test_every_dependency_has_a_debian_package_and_back(self):
        every = keys(self.deps, BUILD_TAGS + RUN_TAGS + EXPORT_TAGS +
                     TEST_TAGS)
        tagged = debian_keys()
        self.assertEqual(sorted(every - set(tagged)), [],
                         "package.xml dependencies without a line "
                         "'<debian package>  # <key>' in "
                         "scripts/debian-packages.txt")
        self.assertEqual(sorted(set(tagged) - every), [],
                         "keys of scripts/debian-packages.txt that "
                         "package.xml does not name")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
