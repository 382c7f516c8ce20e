#!/usr/bin/env python3
"""Checks that every relative Markdown link target in the given files (default: every tracked *.md)
exists. Links inside code spans and code blocks are not links. Exit 1 naming each broken link.
Usage: scripts/doc_links.py [FILE.md ...]   (from anywhere)"""
import os
import re
import subprocess
import sys

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
files = sys.argv[1:] or subprocess.run(["git", "-C", root, "ls-files", "*.md"], capture_output=True, text=True,
                                       check=True).stdout.split()
broken = 0
for name in files:
    path = name if os.path.isabs(name) else os.path.join(root, name)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    text = re.sub(r"```.*?```", "", text, flags=re.S)  # code blocks
    text = re.sub(r"`[^`\n]*`", "", text)  # code spans
    for m in re.finditer(r"\]\(([^)\s]+)\)", text):
        target = m.group(1).split("#")[0]
        if not target or re.match(r"^[a-z]+:", target):
            continue  # an anchor in the same file, or a URL
        if not os.path.exists(os.path.normpath(os.path.join(os.path.dirname(path), target))):
            print(f"{os.path.relpath(path, root)}: broken link {m.group(1)}")
            broken += 1
sys.exit(1 if broken else 0)
