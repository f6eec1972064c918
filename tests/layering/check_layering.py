#!/usr/bin/env python3
"""Fails when an #include runs up the layers: apps -> plugins -> libraries -> core.

Layers by where a file lives: the framework (core/src, core/include), the libraries
(the twin in core/sim, one library per domain folder core/sim/<domain> with its headers
in core/sim/<domain>/include, GG-CNN in core/ggcnn, the hardware support in core/hw),
plugins/, apps/. A file may include its own layer and those below; a plugin includes no
other plugin's files.
Within the twin, a domain's file may include the headers of its own library and of the
libraries it links (core/sim/<domain>/CMakeLists.txt: ggtwin::sim_<other>), directly or
PUBLIC through them; its public headers only those its consumers get too (its PUBLIC
links and theirs). The links must not run in a circle.
Usage: check_layering.py REPO_ROOT | --self-test
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)
SOURCES = (".h", ".hpp", ".cc", ".cpp", ".c")
LAYERS = ["core", "libraries", "plugins", "apps"]


def layer_of(rel):
    parts = rel.split("/")
    if parts[0] == "apps":
        return "apps"
    if parts[0] == "plugins":
        return "plugins"
    if parts[0] == "core":
        if parts[1] in ("sim", "hw", "ggcnn"):
            return "libraries"
        return "core"
    return None


def sim_domain(rel):
    """The twin's domain folder a file lives in (core/sim/<domain>/...), or None."""
    parts = rel.split("/")
    return parts[2] if parts[:2] == ["core", "sim"] and len(parts) > 3 else None


LINK_CALL = re.compile(r"target_link_libraries\s*\(\s*ggtwin_sim_(\w+)\b([^)]*)\)", re.S)
VISIBILITY = ("PUBLIC", "PRIVATE", "INTERFACE")


def sim_links(root, domains):
    """{domain: {other: visibility}} from each domain's target_link_libraries calls."""
    links = {}
    for d in domains:
        links[d] = {}
        path = os.path.join(root, "core", "sim", d, "CMakeLists.txt")
        if not os.path.exists(path):
            continue
        with open(path, encoding="utf-8") as fh:
            text = re.sub(r"#[^\n]*", "", fh.read())
        for target, args in LINK_CALL.findall(text):
            if target != d:
                continue
            vis = "PUBLIC"  # the plain signature's links are transitive
            for tok in args.split():
                if tok in VISIBILITY:
                    vis = tok
                elif tok.startswith("ggtwin::sim_"):
                    other = tok[len("ggtwin::sim_"):]
                    if links[d].get(other) not in ("PUBLIC", "INTERFACE"):  # PUBLIC once wins
                        links[d][other] = vis
    return links


def sim_reach(links):
    """Per domain: what its sources may include (own, links, their PUBLIC closure) and
    what its public headers may include (own and its PUBLIC closure)."""
    public = {d: {o for o, v in ls.items() if v in ("PUBLIC", "INTERFACE")} for d, ls in links.items()}

    def closure(start):
        seen, todo = set(), list(start)
        while todo:
            o = todo.pop()
            if o not in seen:
                seen.add(o)
                todo.extend(public.get(o, ()))
        return seen

    sources = {d: {d} | closure(ls) for d, ls in links.items()}
    headers = {d: {d} | closure(public[d]) for d in links}
    return sources, headers


def sim_cycles(links):
    """Domains that reach themselves through their links."""
    out = []
    for d in sorted(links):
        seen, todo = set(), list(links[d])
        while todo:
            o = todo.pop()
            if o not in seen:
                seen.add(o)
                todo.extend(links.get(o, {}))
        if d in seen:
            out.append(d)
    return out


def plugin_folder(rel):
    parts = rel.split("/")
    return parts[1] if parts[0] == "plugins" and len(parts) > 2 else None


def main(root):
    files = []
    for top in ("core", "plugins", "apps"):
        for d, _, names in os.walk(os.path.join(root, top)):
            for n in names:
                if n.endswith(SOURCES):
                    files.append(os.path.relpath(os.path.join(d, n), root).replace(os.sep, "/"))
    by_suffix = {}
    for f in files:
        by_suffix.setdefault(os.path.basename(f), []).append(f)
    # "ggtwin/sim/x.h" -> core/sim/<domain>/include/ggtwin/sim/x.h
    sim_headers = {}
    for f in files:
        parts = f.split("/")
        if sim_domain(f) and parts[3] == "include":
            sim_headers["/".join(parts[4:])] = f
    domains = sorted({sim_domain(f) for f in files if sim_domain(f)})
    links = sim_links(root, domains)
    may_source, may_header = sim_reach(links)
    problems = [f"core/sim/{d}: its library's links run in a circle back to it"
                for d in sim_cycles(links)]
    for f in sorted(files):
        here = layer_of(f)
        with open(os.path.join(root, f), encoding="utf-8", errors="replace") as fh:
            text = fh.read()
        for inc in INCLUDE.findall(text):
            local = os.path.normpath(os.path.join(os.path.dirname(f), inc)).replace(os.sep, "/")
            if local in files:
                target = local
            elif inc in sim_headers:
                target = sim_headers[inc]
            elif inc.startswith("ggtwin/sim/"):
                problems.append(f"{f}: includes \"{inc}\", which no core/sim/*/include holds")
                continue
            elif inc.startswith("ggtwin/"):
                target = "core/include/" + inc
            else:
                hits = [c for c in by_suffix.get(os.path.basename(inc), []) if c.endswith("/" + inc)]
                if not hits:
                    continue  # a generated or system header
                target = hits[0]
            there = layer_of(target)
            if there is None:
                continue
            if LAYERS.index(there) > LAYERS.index(here):
                problems.append(f"{f}: includes \"{inc}\" ({there}) from the {here} layer")
            elif here == "plugins" and there == "plugins":
                mine, theirs = plugin_folder(f), plugin_folder(target)
                if theirs and mine != theirs:
                    problems.append(f"{f}: includes \"{inc}\", a file of plugin '{theirs}'")
            mine, theirs = sim_domain(f), sim_domain(target)
            if mine and theirs and mine != theirs:
                in_header = f.split("/")[3] == "include"
                allowed = (may_header if in_header else may_source)[mine]
                if theirs not in allowed:
                    how = "PUBLIC " if in_header else ""
                    problems.append(f"{f}: includes \"{inc}\" of sim_{theirs}, which "
                                    f"ggtwin_sim_{mine} does not {how}link")
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} problem(s) with the layering (apps -> plugins -> libraries -> core, "
              "and the twin's libraries by their links)")
        return 1
    print(f"layering: {len(files)} files, every include runs down")
    return 0


def self_test():
    """The check finds each kind of include that runs back up, and passes a clean tree."""
    import tempfile

    def tree(files):
        root = tempfile.mkdtemp(prefix="layering_")
        for rel, text in files.items():
            path = os.path.join(root, rel)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as fh:
                fh.write(text)
        return root

    base = {
        "core/include/ggtwin/a.h": "",
        # Twin domains: w links v PUBLIC, v links u PRIVATE; z links w.
        "core/sim/u/include/ggtwin/sim/u.h": "",
        "core/sim/v/include/ggtwin/sim/v.h": "",
        "core/sim/v/src/v.cc": '#include "ggtwin/sim/u.h"\n',
        "core/sim/v/CMakeLists.txt": "target_link_libraries(ggtwin_sim_v PRIVATE ggtwin::sim_u)\n",
        "core/sim/w/include/ggtwin/sim/w.h": '#include "ggtwin/a.h"\n#include "ggtwin/sim/v.h"\n',
        "core/sim/w/src/w.cc": '#include "ggtwin/sim/w.h"\n',
        "core/sim/w/CMakeLists.txt": ("target_link_libraries(ggtwin_sim_w PUBLIC ggtwin::core\n"
                                      "  ggtwin::sim_v)  # the world\n"),
        "core/sim/z/include/ggtwin/sim/z/z.h": "",
        "core/sim/z/src/z.cc": '#include "ggtwin/sim/z/z.h"\n#include "ggtwin/sim/v.h"\n',
        "core/sim/z/CMakeLists.txt": "target_link_libraries(ggtwin_sim_z PRIVATE ggtwin::sim_w)\n",
        "plugins/p/p.cc": '#include "ggtwin/sim/w.h"\n#include "t.h"\n',
        "core/hw/common/t.h": '#include "ggtwin/a.h"\n',
        "plugins/q/q_internal.h": "",
        "apps/x/main.cc": '#include "q_internal.h"\n',
    }
    assert main(tree(base)) == 0, "a clean tree failed"
    for bad in ({"core/src/b.cc": '#include "ggtwin/sim/w.h"\n'},
                {"core/sim/w/src/c.cc": '#include "q_internal.h"\n'},
                {"core/src/d.cc": '#include "t.h"\n'},
                {"core/hw/common/u.cc": '#include "q_internal.h"\n'},
                {"plugins/p/r.cc": '#include "q_internal.h"\n'},
                {"plugins/q/s.cc": '#include "main.cc"\n'},
                {"plugins/q/t.cc": '#include "ggtwin/sim/gone.h"\n'},
                # a header of a library w does not link, nor through a PUBLIC link
                {"core/sim/w/src/e.cc": '#include "ggtwin/sim/u.h"\n'},
                {"core/sim/v/src/f.cc": '#include "ggtwin/sim/z/z.h"\n'},
                # a public header that includes a PRIVATE link's header
                {"core/sim/z/include/ggtwin/sim/z/g.h": '#include "ggtwin/sim/w.h"\n'},
                # links in a circle
                {"core/sim/u/CMakeLists.txt": "target_link_libraries(ggtwin_sim_u PUBLIC ggtwin::sim_w)\n"}):
        assert main(tree({**base, **bad})) == 1, f"not caught: {bad}"
    print("layering self-test: every kind of violation caught")
    return 0


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--self-test":
        sys.exit(self_test())
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
