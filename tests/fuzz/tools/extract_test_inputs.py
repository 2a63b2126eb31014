#!/usr/bin/env python3
"""Writes the inline inputs of the readers' tests (string literals, adjacent ones joined, and raw
strings) as seed files of the fuzz targets' corpus: tests/fuzz/corpus/<target>/test-<hash>.

Run from the source tree's root after adding malformed inputs to a test:
    python3 tests/fuzz/tools/extract_test_inputs.py
Inputs that a test builds in code (a valid file with one value replaced) are not found: write
those by hand into the corpus when they matter.
"""
import hashlib
import pathlib
import re

SOURCES = {
    "fuzz_project": ["tests/model/tst_project.cpp", "tests/model/tst_session_files.cpp",
                     "tests/model/tst_timing_files.cpp", "tests/model/tst_plan_input.cpp"],
    "fuzz_motion_file": ["tests/model/tst_motion_file.cpp", "tests/model/tst_motion_stream.cpp",
                         "tests/model/tst_gltf.cpp"],
    "fuzz_recording": ["tests/model/tst_recording.cpp", "tests/model/tst_recording_import.cpp"],
    "fuzz_vehicle_recording": ["tests/model/tst_vehicle_recording.cpp"],
    "fuzz_ground_motion": ["tests/model/tst_ground_motion.cpp"],
    "fuzz_via_points": ["tests/widgets/tst_document.cpp", "tests/widgets/tst_editing.cpp"],
    "fuzz_scene": ["tests/model/tst_scene_link.cpp"],
}
RAW = re.compile(r'R"([^(\s]*)\((.*?)\)\1"', re.S)
# Adjacent ordinary literals ("a" "b" ...), joined as the compiler joins them.
LITERALS = re.compile(r'(?:"(?:[^"\\\n]|\\.)*"\s*)+')
ONE = re.compile(r'"((?:[^"\\\n]|\\.)*)"')


def decode(body):
    out = bytearray()
    i = 0
    simple = {"n": 10, "t": 9, "r": 13, "0": 0, "\\": 92, '"': 34, "'": 39, "a": 7, "b": 8,
              "f": 12, "v": 11, "?": 63}
    raw = body.encode("utf-8")
    while i < len(raw):
        c = raw[i]
        if c == 92 and i + 1 < len(raw):
            e = chr(raw[i + 1])
            if e == "x":
                j = i + 2
                while j < len(raw) and chr(raw[j]) in "0123456789abcdefABCDEF":
                    j += 1
                out.append(int(raw[i + 2:j], 16) & 0xFF)
                i = j
                continue
            if e in "01234567" and i + 2 < len(raw) and chr(raw[i + 2]) in "01234567":
                j = i + 1
                while j < len(raw) and j < i + 4 and chr(raw[j]) in "01234567":
                    j += 1
                out.append(int(raw[i + 1:j], 8) & 0xFF)
                i = j
                continue
            out.append(simple.get(e, raw[i + 1]))
            i += 2
            continue
        out.append(c)
        i += 1
    return bytes(out)


def inputs(text):
    for match in RAW.finditer(text):
        yield match.group(2).encode("utf-8")
    text = RAW.sub("", text)
    for match in LITERALS.finditer(text):
        yield b"".join(decode(m.group(1)) for m in ONE.finditer(match.group(0)))


def main():
    root = pathlib.Path(__file__).resolve().parents[3]
    for target, sources in SOURCES.items():
        folder = root / "tests/fuzz/corpus" / target
        folder.mkdir(parents=True, exist_ok=True)
        for old in folder.glob("test-*"):
            old.unlink()
        for source in sources:
            for data in inputs((root / source).read_text(encoding="utf-8")):
                # A file's contents, not a name, a message or a format string.
                if len(data) < 8 or len(data) > 65536 or not (b"\n" in data or b"{" in data):
                    continue
                name = "test-" + hashlib.sha1(data).hexdigest()[:12]
                (folder / name).write_bytes(data)


if __name__ == "__main__":
    main()
