#!/usr/bin/env python3
"""key_names_once.py SWARMNAV ROOT: every scene key is named once, in its row of the key table
(src/keys/scene_keys.cc). Code elsewhere in src/ and plugin/ refers to a key through the member it is
bound to (KeyOf, keys/scene_settings.h), so no string literal there spells a key of `swarmnav keys`: not
its name ("lidar/rays"), not its <custom> name ("swarmnav/lidar/rays"), not its YAML spelling
("lidar.rays"), not the fixed part of a per-car or per-pedestrian key ("ped/"). A one-word key ("seed",
"planner") counts only as a call's argument in code that handles keys, since the same words are JSON
fields and CLI words elsewhere. A key named inside a sentence (a message, a help text) or in ALLOWED
(below the keys library) is listed but allowed. Exit 1 when any key is spelled as code."""
import os
import re
import subprocess
import sys

TABLE = os.path.join("src", "keys", "scene_keys.cc")
LITERAL = re.compile(r'"((?:[^"\\\n]|\\.)*)"')
WORD = re.compile(r"[A-Za-z0-9_/.<>]+")
# Code that handles scene keys (reads, writes, checks or sets them).
USES_KEYS = re.compile(r"(?<!::)\b(KeyReader|CustomKeys|SceneKey|KeyOf|WriteCustomKey|ApplyOptions|ValidateKeys|CheckKeyValue|FindSceneKey|DeclaredKey)\b")


# Spellings that stay, in layers below the keys library (which cannot name a key by its member).
ALLOWED = {
    # docs/output-files.md (generated from the output schema): where a gap-study field comes from.
    (os.path.join("src", "eval", "output_schema.cc"), "swarmnav/localization/latency"),
    # ORCA's PlannerInfo::keys: the scene keys a planner reads, each one checked to be a declared
    # numeric key of SceneSettings (tests/keys/scene_settings_test.cc, PlannersReadDeclaredKeys).
    (os.path.join("src", "planners", "builtin_planners.cc"), "orca/time_horizon"),
    (os.path.join("src", "planners", "builtin_planners.cc"), "orca/time_horizon_obstacle"),
}


def key_names(swarmnav):
    out = subprocess.run([swarmnav, "keys"], check=True, capture_output=True, text=True).stdout
    names = [m.group(1).replace("{", "<").replace("}", ">")
             for m in (re.match(r"\| `([^`]+)` \|", line) for line in out.splitlines()[2:]) if m]
    if len(names) < 100:
        sys.exit(f"key_names_once: `{swarmnav} keys` listed only {len(names)} keys")
    return names


def without_comments(text):
    """The text with // and /* */ comments blanked, string and character literals kept."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def spellings(name):
    """The words of a literal that spell key `name`."""
    if "<" in name:  # the fixed part before the placeholder: "goal/", "ped/"
        head = name[:name.index("<")]
        return {head, "swarmnav/" + head}
    words = {name, "swarmnav/" + name}
    if "/" in name:
        words.add(name.replace("/", "."))
    return words


def main():
    swarmnav, root = sys.argv[1], sys.argv[2]
    keys = [(n, spellings(n)) for n in key_names(swarmnav)]
    code, prose = [], []
    for top in ("src", "plugin"):
        for folder, _, files in sorted(os.walk(os.path.join(root, top))):
            for f in sorted(files):
                if not f.endswith((".cc", ".h")):
                    continue
                rel = os.path.relpath(os.path.join(folder, f), root)
                if rel == TABLE:
                    continue
                raw = open(os.path.join(root, rel), encoding="utf-8").read()
                uses_keys = bool(USES_KEYS.search(raw))
                for lineno, line in enumerate(without_comments(raw).splitlines(), 1):
                    for m in LITERAL.finditer(line):
                        lit = m.group(1).replace('\\"', '"')
                        words = {w.rstrip(".") for w in WORD.findall(lit)}
                        for name, spelled in keys:
                            if not spelled & words:
                                continue
                            if "/" not in name and lit != "swarmnav/" + name and "swarmnav/" + name not in words:
                                if not (uses_keys and lit == name and line[:m.start()].rstrip().endswith("(")):
                                    continue
                            hit = f"{rel}:{lineno}: \"{m.group(1)}\" ({name})"
                            sentence = " " in lit and 'name="' not in lit  # not an MJCF element written by hand
                            if (rel, lit) in ALLOWED or sentence:
                                prose.append(hit)
                            else:
                                code.append(hit)
    for h in code:
        print("spelled as code:", h)
    for h in prose:
        print("named in text:", h)
    print(f"{len(code)} key name(s) spelled as code outside {TABLE}; {len(prose)} named in messages or docs")
    return 1 if code else 0


if __name__ == "__main__":
    sys.exit(main())
