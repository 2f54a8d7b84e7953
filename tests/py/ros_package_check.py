#!/usr/bin/env python3
"""Checks the repository's ROS 2 packaging without colcon or ROS installed, for
tests/ros_package.rs. Prints one JSON object with what it found.

package.xml (both packages) against the rules of the format-3 schema (REP 149,
package_format3.xsd), checked here by hand because the schema cannot be fetched offline:
  - root element <package format="3">;
  - children in the schema's order: name, version, description, maintainer (1+, each with an
    email attribute), license (1+), then url/author, then dependency elements, then at most
    one export last; no unknown elements;
  - name matches ^[a-z][a-z0-9_]*[a-z0-9]$ (REP 144), version is MAJOR.MINOR.PATCH;
  - export/build_type present (colcon chooses the builder from it).
Launch files: Python ones are parsed with `ast` (never run) and every launch_ros Node(...)
call's package/executable/arguments/parameters reported; XML ones parsed with ElementTree.
The workspace crawl follows colcon's recursive discovery rule (a directory holding a
package.xml or Cargo.toml is a package and is not descended into; symlinks are followed).
"""
import ast
import json
import os
import re
import sys
import tempfile
import tomllib
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

DEPENDS = {"buildtool_depend", "buildtool_export_depend", "build_depend", "build_export_depend",
           "depend", "exec_depend", "test_depend", "doc_depend", "conflict", "replace",
           "group_depend", "member_of_group"}
# Schema order: each child's rank must not decrease.
RANK = {"name": 0, "version": 1, "description": 2, "maintainer": 3, "license": 4,
        "url": 5, "author": 5, **{d: 6 for d in DEPENDS}, "export": 7}


def check_package_xml(path):
    errors = []
    root = ET.parse(path).getroot()
    if root.tag != "package" or root.get("format") != "3":
        errors.append("root must be <package format=\"3\">")
    last = -1
    counts = {}
    for child in root:
        if child.tag not in RANK:
            errors.append(f"unknown element <{child.tag}>")
            continue
        if RANK[child.tag] < last:
            errors.append(f"<{child.tag}> out of schema order")
        last = max(last, RANK[child.tag])
        counts[child.tag] = counts.get(child.tag, 0) + 1
        if child.tag == "maintainer" and not child.get("email"):
            errors.append("maintainer without email")
    for tag in ("name", "version", "description"):
        if counts.get(tag) != 1:
            errors.append(f"exactly one <{tag}> required")
    for tag in ("maintainer", "license"):
        if counts.get(tag, 0) < 1:
            errors.append(f"at least one <{tag}> required")
    if counts.get("export", 0) > 1:
        errors.append("at most one <export>")
    name = root.findtext("name", "")
    if not re.fullmatch(r"[a-z][a-z0-9_]*[a-z0-9]", name):
        errors.append(f"name '{name}' is not a valid ROS package name")
    if not re.fullmatch(r"\d+\.\d+\.\d+", root.findtext("version", "")):
        errors.append("version must be MAJOR.MINOR.PATCH")
    build_type = root.findtext("export/build_type")
    if not build_type:
        errors.append("export/build_type missing")
    deps = {t: [e.text for e in root.findall(t)] for t in DEPENDS if root.findall(t)}
    return {"name": name, "build_type": build_type, "errors": errors, "deps": deps}


def const(node):
    if isinstance(node, ast.Constant):
        return node.value
    if isinstance(node, (ast.List, ast.Tuple)):
        return [const(e) for e in node.elts]
    if isinstance(node, ast.Call):
        fn = getattr(node.func, "attr", getattr(node.func, "id", ""))
        return {"call": fn, "args": [const(a) for a in node.args]}
    return {"expr": ast.unparse(node)}


def check_launch_py(path):
    tree = ast.parse(open(path).read(), path)
    funcs = [f.name for f in tree.body if isinstance(f, ast.FunctionDef)]
    nodes, args = [], []
    for n in ast.walk(tree):
        if isinstance(n, ast.Call):
            fn = getattr(n.func, "id", getattr(n.func, "attr", ""))
            kw = {k.arg: const(k.value) for k in n.keywords}
            if fn == "Node":
                nodes.append(kw)
            elif fn == "DeclareLaunchArgument":
                args.append({"name": const(n.args[0]), **kw})
    return {"functions": funcs, "nodes": nodes, "arguments": args}


def check_launch_xml(path):
    root = ET.parse(path).getroot()
    return {"root": root.tag,
            "args": {a.get("name"): a.get("default") for a in root.findall("arg")},
            "nodes": [{"pkg": n.get("pkg"), "exec": n.get("exec"), "name": n.get("name"),
                       "args": n.get("args"), "params": [p.get("from") for p in n.findall("param")]}
                      for n in root.findall("node")]}


def crawl(base):
    """colcon's recursive discovery: identified packages are not descended into."""
    found = {}
    for dirpath, dirnames, filenames in os.walk(base, followlinks=True):
        if "package.xml" in filenames:
            found[os.path.relpath(dirpath, base)] = ET.parse(
                os.path.join(dirpath, "package.xml")).getroot().findtext("name")
            del dirnames[:]
        elif "Cargo.toml" in filenames:
            found[os.path.relpath(dirpath, base)] = "cargo"
            del dirnames[:]
        else:
            dirnames[:] = sorted(d for d in dirnames if not d.startswith("."))
    return found


def main():
    launch = os.path.join(ROOT, "launch")
    out = {
        "packages": {p: check_package_xml(os.path.join(ROOT, p))
                     for p in ("package.xml", "msg/package.xml")},
        "launch_py": {f: check_launch_py(os.path.join(launch, f))
                      for f in sorted(os.listdir(launch)) if f.endswith(".launch.py")},
        "launch_xml": {f: check_launch_xml(os.path.join(launch, f))
                       for f in sorted(os.listdir(launch)) if f.endswith(".launch.xml")},
        "install_to_share": tomllib.load(open(os.path.join(ROOT, "Cargo.toml"), "rb"))
        .get("package", {}).get("metadata", {}).get("ros", {}).get("install_to_share"),
    }
    with tempfile.TemporaryDirectory() as ws:
        src = os.path.join(ws, "src")
        os.makedirs(src)
        os.symlink(ROOT, os.path.join(src, "wheel_reconfig"))
        out["crawl_plain"] = crawl(src)
        # As the README says: the interface package linked next to the crate.
        os.symlink(os.path.join(ROOT, "msg"), os.path.join(src, "wheel_reconfig_msgs"))
        out["crawl_linked"] = crawl(src)
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
