#!/usr/bin/env python3
"""make_zip.py OUT.zip PATH...: a zip holding the files under each PATH with their paths as given
(relative to the current folder), the way the dataset publishers pack them (`python3 -m zipfile
-c` would keep only the last part of each path)."""
import os
import sys
import zipfile

with zipfile.ZipFile(sys.argv[1], "w", zipfile.ZIP_DEFLATED) as z:
    for top in sys.argv[2:]:
        if os.path.isfile(top):
            z.write(top, top)
        for root, dirs, files in os.walk(top):
            dirs.sort()
            for f in sorted(files):
                z.write(os.path.join(root, f), os.path.join(root, f))
