#!/usr/bin/env python3
"""Hostile-user mutation runner for the redline binary (issue 21, README "Reliability").

Takes real seed files of every kind the binary reads (car files, track specs, heightmaps, OBJ,
glTF and Collada meshes, centerline CSVs, replays, ghosts, records databases, settings), mutates
them reproducibly from --seed, runs the command that reads each kind under a timeout with stdin
closed and a scratch XDG_DATA_HOME/XDG_CONFIG_HOME, and classifies every run: exit 0/1/2, crash
(a signal other than the timeout's, exit 134/139, a sanitizer report), hang (the timeout), and
flags (an exit 2 whose stderr is not exactly one line, an exit 0 whose --json stdout is not valid
JSON or holds NaN or null lengths, a records database changed by a run that exited 2).

Python 3 standard library only. Usage: scripts/mutate --help. Writes runs.jsonl, summary.md and
failures/<run>/ (the inputs, the command, its output) into --out.
"""

import argparse
import base64
import hashlib
import json
import multiprocessing
import os
import random
import re
import resource
import shutil
import signal
import sqlite3
import stat
import struct
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Runs per kind out of the default 3600, and how much each costs: many cheap `track info` and
# `test brake`, fewer `drive`s and `play`s (the settings and ghost kinds need the game window).
KIND_WEIGHTS = {
    "car": 520,
    "track": 520,
    "heightmap": 250,
    "obj": 250,
    "gltf": 370,
    "collada": 220,
    "centerline": 260,
    "replay": 450,
    "ghost": 90,
    "records": 330,
    "records_drive": 280,
    "settings": 60,
}
DEFAULT_RUNS = sum(KIND_WEIGHTS.values())
DB_KINDS = ("records", "records_drive")

EXTREMES = ["0", "-1", "1e6", "1e38", "1e308", "-1e308", "nan", "inf", "-inf", "9223372036854775807",
            "820000", "1e15", "-0", "1e-320", "18446744073709551616", "-9223372036854775808"]
EXTREME_FLOATS = [0.0, -1.0, 1e6, 1e38, -1e38, 3.4028235e38, float("nan"), float("inf"), float("-inf"),
                  820000.0, 1e15, 1e-45, -0.0, 2.0, -2.0]
EXTREME_DOUBLES = [0.0, -1.0, 1e6, 1e38, 1e308, -1e308, float("nan"), float("inf"), float("-inf"),
                   820000.0, 1e15, 5e-324, -0.0, 9.223372036854775807e18]
EXTREME_U32 = [0, 1, 2, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF, 0xFFFFFFFE, 820000, 1000, 1001, 64, 65]
EXTREME_U64 = [0, 1, 2**63 - 1, 2**63, 2**64 - 1, 820000, 10**15]
NON_UTF8 = [b"\xff", b"\xfe\xff", b"\xc3\x28", b"\xed\xa0\x80", b"\xc0\xaf", b"\x80", b"\xf8\x88\x80\x80\x80",
            b"\x00", b"\xef\xbb\xbf"]
CRASH_SIGNALS = {4, 5, 6, 7, 8, 11, 31}


# ---------------------------------------------------------------------------------------------
# Small helpers


def fnv1a64(data):
    h = 0xCBF29CE484222325
    for c in data:
        h ^= c
        h = (h * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def sha256_path(path):
    try:
        st = os.lstat(path)
    except OSError:
        return "missing"
    if not stat.S_ISREG(st.st_mode):
        return "type:%o" % stat.S_IFMT(st.st_mode)
    try:
        with open(path, "rb") as f:
            return hashlib.sha256(f.read()).hexdigest()
    except OSError as e:
        return "unreadable:%s" % e.errno


def read(path):
    with open(path, "rb") as f:
        return f.read()


def write(path, data):
    with open(path, "wb") as f:
        f.write(data)


def short(b, n=120):
    s = b if isinstance(b, str) else b.decode("utf-8", "backslashreplace")
    return s if len(s) <= n else s[:n] + "...(%d chars)" % len(s)


# ---------------------------------------------------------------------------------------------
# Generic byte mutations (every kind)


def m_flip_bits(rng, data, log):
    if not data:
        return data
    b = bytearray(data)
    for _ in range(rng.choice([1, 1, 2, 4, 8])):
        i = rng.randrange(len(b))
        bit = rng.randrange(8)
        b[i] ^= 1 << bit
        log.append("flip bit %d of byte %d" % (bit, i))
    return bytes(b)


def m_truncate(rng, data, log):
    n = rng.choice([0, 1, rng.randrange(len(data) + 1), rng.randrange(len(data) + 1), max(len(data) - 1, 0)])
    log.append("truncate to %d of %d bytes" % (n, len(data)))
    return data[:n]


def m_insert_random(rng, data, log):
    i = rng.randrange(len(data) + 1)
    junk = bytes(rng.randrange(256) for _ in range(rng.choice([1, 4, 16, 64])))
    log.append("insert %d random bytes at %d: %s" % (len(junk), i, junk.hex()))
    return data[:i] + junk + data[i:]


def m_delete_range(rng, data, log):
    if not data:
        return data
    i = rng.randrange(len(data))
    n = rng.choice([1, 8, 64, 1024])
    log.append("delete bytes %d..%d" % (i, i + n))
    return data[:i] + data[i + n:]


def m_duplicate_range(rng, data, log):
    if not data:
        return data
    i = rng.randrange(len(data))
    n = rng.choice([1, 16, 256, 4096])
    j = rng.randrange(len(data) + 1)
    log.append("copy bytes %d..%d to %d" % (i, i + n, j))
    return data[:j] + data[i:i + n] + data[j:]


def m_non_utf8(rng, data, log):
    i = rng.randrange(len(data) + 1)
    junk = rng.choice(NON_UTF8)
    log.append("insert non-UTF-8 bytes %s at %d" % (junk.hex(), i))
    return data[:i] + junk + data[i:]


def m_append_garbage(rng, data, log):
    junk = rng.choice([b"\n", b"\x00" * 16, bytes(rng.randrange(256) for _ in range(32)), b"garbage\n" * 100])
    log.append("append %d bytes" % len(junk))
    return data + junk


BYTE_MUTATORS = [m_flip_bits, m_truncate, m_insert_random, m_delete_range, m_duplicate_range, m_non_utf8,
                 m_append_garbage]


# ---------------------------------------------------------------------------------------------
# Text mutations (TOML, CSV, OBJ, XML and JSON text)

NUMBER_RE = re.compile(rb"(?<![\w.])[-+]?\d[\d_]*(?:\.\d+)?(?:[eE][-+]?\d+)?(?![\w.])")
TOML_STRING_RE = re.compile(rb'"(?:[^"\\\n]|\\.)*"')
TOML_KEY_RE = re.compile(rb"^[ \t]*([A-Za-z0-9_.\-]+)[ \t]*=", re.M)


def lines_of(data):
    return data.split(b"\n")


def m_replace_number(rng, data, log):
    nums = list(NUMBER_RE.finditer(data))
    if not nums:
        return m_insert_random(rng, data, log)
    value = rng.choice(EXTREMES).encode()
    if rng.random() < 0.8:
        m = rng.choice(nums)
        log.append("number at byte %d %r -> %r" % (m.start(), m.group().decode(), value.decode()))
        return data[:m.start()] + value + data[m.end():]
    # Every number on one line.
    line_no = data.count(b"\n", 0, rng.choice(nums).start())
    ls = lines_of(data)
    ls[line_no] = NUMBER_RE.sub(value, ls[line_no])
    log.append("every number on line %d -> %r" % (line_no + 1, value.decode()))
    return b"\n".join(ls)


def m_delete_line(rng, data, log):
    ls = lines_of(data)
    i = rng.randrange(len(ls))
    log.append("delete line %d: %s" % (i + 1, short(ls[i], 60)))
    del ls[i]
    return b"\n".join(ls)


def m_duplicate_line(rng, data, log):
    ls = lines_of(data)
    i = rng.randrange(len(ls))
    n = rng.choice([1, 1, 2, 100])
    log.append("duplicate line %d x%d: %s" % (i + 1, n, short(ls[i], 60)))
    ls[i:i + 1] = [ls[i]] * (n + 1)
    return b"\n".join(ls)


def m_swap_lines(rng, data, log):
    ls = lines_of(data)
    if len(ls) < 2:
        return data
    i, j = rng.randrange(len(ls)), rng.randrange(len(ls))
    ls[i], ls[j] = ls[j], ls[i]
    log.append("swap lines %d and %d" % (i + 1, j + 1))
    return b"\n".join(ls)


def m_crlf(rng, data, log):
    choice = rng.choice(["crlf", "cr", "mixed"])
    log.append("line ends: %s" % choice)
    if choice == "crlf":
        return data.replace(b"\n", b"\r\n")
    if choice == "cr":
        return data.replace(b"\n", b"\r")
    ls = lines_of(data)
    return b"".join(l + (b"\r\n" if rng.random() < 0.5 else b"\n") for l in ls)


def m_long_line(rng, data, log):
    n = rng.choice([1000, 100000, 1000000])
    ls = lines_of(data)
    i = rng.randrange(len(ls) + 1)
    ls.insert(i, b"x" * n)
    log.append("insert a line of %d 'x' at line %d" % (n, i + 1))
    return b"\n".join(ls)


TEXT_MUTATORS = [m_replace_number, m_replace_number, m_replace_number, m_delete_line, m_duplicate_line,
                 m_swap_lines, m_crlf, m_long_line]


# TOML-specific


def m_toml_delete_key(rng, data, log):
    keys = list(TOML_KEY_RE.finditer(data))
    if not keys:
        return m_delete_line(rng, data, log)
    m = rng.choice(keys)
    end = data.find(b"\n", m.start())
    end = len(data) if end < 0 else end
    # A multi-line array: delete up to its closing bracket.
    value = data[m.end():end]
    if value.count(b"[") > value.count(b"]"):
        close = data.find(b"]\n", end)
        end = len(data) if close < 0 else close + 1
    log.append("delete key %s" % m.group(1).decode(errors="replace"))
    return data[:m.start()] + data[end:]


def m_toml_duplicate_key(rng, data, log):
    keys = list(TOML_KEY_RE.finditer(data))
    if not keys:
        return m_duplicate_line(rng, data, log)
    m = rng.choice(keys)
    end = data.find(b"\n", m.start())
    end = len(data) if end < 0 else end
    line = data[m.start():end]
    log.append("duplicate key line: %s" % short(line, 60))
    return data[:end] + b"\n" + line + data[end:]


def m_toml_long_string(rng, data, log):
    strings = list(TOML_STRING_RE.finditer(data))
    n = rng.choice([1000, 100000, 1000000])
    filler = rng.choice([b"A", b"\xc3\xa9", b"\\u00e9", b" "]) * n
    if not strings:
        log.append("append a %d-byte string key" % len(filler))
        return data + b'\nlong = "' + filler + b'"\n'
    m = rng.choice(strings)
    log.append("string %s -> %d-byte string of %r" % (short(m.group(), 40), len(filler), filler[:6]))
    return data[:m.start()] + b'"' + filler + b'"' + data[m.end():]


def m_toml_multiline_string(rng, data, log):
    strings = list(TOML_STRING_RE.finditer(data))
    if not strings:
        return data + b'\nname = """first\nsecond"""\n'
    m = rng.choice(strings)
    inner = m.group()[1:-1]
    new = rng.choice([b'"""' + inner + b"\nsecond line\n" + b'"""', b"'''" + inner + b"\r\n\x1b[31mred'''",
                      b'"' + inner + b'\\nsecond line"', b'"' + inner + b'\\u0000"'])
    log.append("string %s -> %s" % (short(m.group(), 40), short(new, 60)))
    return data[:m.start()] + new + data[m.end():]


def m_toml_non_utf8_string(rng, data, log):
    strings = list(TOML_STRING_RE.finditer(data))
    if not strings:
        return m_non_utf8(rng, data, log)
    m = rng.choice(strings)
    junk = rng.choice(NON_UTF8)
    log.append("non-UTF-8 %s inside string %s" % (junk.hex(), short(m.group(), 40)))
    return data[:m.end() - 1] + junk + data[m.end() - 1:]


def m_toml_deep_nesting(rng, data, log):
    n = rng.choice([100, 1000, 10000, 100000])
    if rng.random() < 0.5:
        value = b"[" * n + b"1" + b"]" * n
        what = "arrays"
    else:
        value = b"{a=" * n + b"1" + b"}" * n
        what = "inline tables"
    keys = list(TOML_KEY_RE.finditer(data))
    if keys and rng.random() < 0.5:
        m = rng.choice(keys)
        end = data.find(b"\n", m.end())
        end = len(data) if end < 0 else end
        if data[m.end():end].count(b"[") <= data[m.end():end].count(b"]"):
            log.append("key %s = %d nested %s" % (m.group(1).decode(errors="replace"), n, what))
            return data[:m.end()] + b" " + value + data[end:]
    log.append("new key deep = %d nested %s (prepended)" % (n, what))
    return b"deep = " + value + b"\n" + data


def m_toml_type_change(rng, data, log):
    keys = list(TOML_KEY_RE.finditer(data))
    if not keys:
        return m_replace_number(rng, data, log)
    m = rng.choice(keys)
    end = data.find(b"\n", m.end())
    end = len(data) if end < 0 else end
    if data[m.end():end].count(b"[") > data[m.end():end].count(b"]"):
        return m_replace_number(rng, data, log)
    value = rng.choice([b'"text"', b"[]", b"{}", b"true", b"[1, 2, 3]", b"1979-05-27T07:32:00Z", b"[[1, 2], [3]]",
                        b'["a", 1]', b"0x7fffffffffffffff", b"-9223372036854775808", b"9223372036854775808"])
    log.append("key %s value -> %s" % (m.group(1).decode(errors="replace"), value.decode()))
    return data[:m.end()] + b" " + value + data[end:]


def m_toml_tables(rng, data, log):
    headers = list(re.finditer(rb"^\[[^\]\n]*\]+[ \t]*$", data, re.M))
    choice = rng.choice(["dup", "delete", "rename", "array"])
    if not headers:
        return data + b"\n[track]\n"
    m = rng.choice(headers)
    h = m.group()
    log.append("table header %s: %s" % (h.decode(errors="replace"), choice))
    if choice == "dup":
        return data + b"\n" + h + b"\n"
    if choice == "delete":
        return data[:m.start()] + data[m.end():]
    if choice == "rename":
        return data[:m.start()] + b"[zz" + h[1:] + data[m.end():]
    return data[:m.start()] + b"[" + h + b"]" + data[m.end():]


def m_toml_many_points(rng, data, log):
    m = re.search(rb"points\s*=\s*\[", data)
    if not m:
        return m_replace_number(rng, data, log)
    depth, i = 0, m.end() - 1
    while i < len(data):
        depth += {ord("["): 1, ord("]"): -1}.get(data[i], 0)
        if depth == 0:
            break
        i += 1
    n = rng.choice([0, 1, 3, 4, 1000, 20000])
    style = rng.choice(["random", "same", "line", "tiny"])
    pts = []
    for k in range(n):
        if style == "random":
            pts.append("[%d, %d]" % (rng.randrange(-2000, 2000), rng.randrange(-2000, 2000)))
        elif style == "same":
            pts.append("[5, 5]")
        elif style == "line":
            pts.append("[%d, 0]" % k)
        else:
            pts.append("[%g, %g]" % (1e-9 * k, 1e-9 * (k % 2)))
    log.append("points = %d points (%s)" % (n, style))
    return data[:m.start()] + b"points = [" + ", ".join(pts).encode() + b"]" + data[i + 1:]


TOML_MUTATORS = TEXT_MUTATORS + [m_toml_delete_key, m_toml_duplicate_key, m_toml_long_string,
                                 m_toml_multiline_string, m_toml_non_utf8_string, m_toml_deep_nesting,
                                 m_toml_type_change, m_toml_type_change, m_toml_tables]


def mutate_with(rng, data, mutators, log, specials_ok=True):
    k = rng.choice([1, 1, 1, 2, 3])
    for _ in range(k):
        data = rng.choice(mutators)(rng, data, log)
    return data


# ---------------------------------------------------------------------------------------------
# Format-specific mutations


def m_csv(rng, data, log):
    choice = rng.choice(["header", "columns", "blank", "many", "dupes", "reverse", "few"])
    ls = lines_of(data)
    if choice == "header":
        ls[0] = rng.choice([b"", b"x,y,z", b"1,2,3,4,5,6", b"index;x_m;y_m;z_m", b"\xef\xbb\xbf" + ls[0]])
        log.append("header -> %r" % ls[0])
    elif choice == "columns":
        if len(ls) < 2:
            ls.append(b"")
        i = rng.randrange(1, len(ls))
        ls[i] = rng.choice([b"1,2", b"1,2,3,4,5,6,7,8", b",,,,", b"1, 2 , 3,4", b"0x1,0x2,0x3,0x4", b"1e5,1e5,1e5,1e5",
                            b"1,2,3,", b'"1","2","3","4"', b"nan,0,0,0", b"1,inf,0,0"])
        log.append("line %d -> %r" % (i + 1, ls[i]))
    elif choice == "blank":
        i = rng.randrange(len(ls))
        ls.insert(i, rng.choice([b"", b" ", b"\t", b"\r"]))
        log.append("blank-ish line at %d" % (i + 1))
    elif choice == "many":
        body = [l for l in ls[1:] if l]
        ls = [ls[0]] + body * rng.choice([10, 100])
        log.append("every point repeated (%d lines)" % len(ls))
    elif choice == "dupes":
        body = [l for l in ls[1:] if l]
        ls = [ls[0]] + [body[0]] * rng.choice([4, 5, 1000])
        log.append("one point repeated (%d lines)" % len(ls))
    elif choice == "reverse":
        ls = [ls[0]] + ls[:0:-1]
        log.append("points reversed")
    else:
        n = rng.choice([0, 1, 3, 4])
        ls = ls[:1 + n]
        log.append("only %d points" % n)
    return b"\n".join(ls)


def m_obj(rng, data, log):
    choice = rng.choice(["face_oob", "face_neg", "face_short", "face_long", "vertex_short", "mtllib", "unknown",
                         "faces_only", "zero_index"])
    ls = lines_of(data)
    face_lines = [i for i, l in enumerate(ls) if l.startswith(b"f ")]
    vert_lines = [i for i, l in enumerate(ls) if l.startswith(b"v ")]
    if choice == "face_oob" and face_lines:
        i = rng.choice(face_lines)
        ls[i] = b"f %d %d %d" % (rng.choice([999999, 2**31 - 1, 2**31, 2**63, len(vert_lines) + 1]), 1, 2)
    elif choice == "face_neg" and face_lines:
        i = rng.choice(face_lines)
        ls[i] = b"f %d -1 -2" % rng.choice([-1, -999999, -(2**31)])
    elif choice == "face_short" and face_lines:
        i = rng.choice(face_lines)
        ls[i] = rng.choice([b"f", b"f 1", b"f 1 2", b"f 1//", b"f //"])
    elif choice == "face_long" and face_lines:
        i = rng.choice(face_lines)
        ls[i] = b"f " + b" ".join(b"%d" % (k % max(len(vert_lines), 1) + 1) for k in range(rng.choice([4, 100, 10000])))
    elif choice == "vertex_short" and vert_lines:
        i = rng.choice(vert_lines)
        ls[i] = rng.choice([b"v", b"v 1", b"v 1 2", b"v nan nan nan", b"v 1e38 1e38 1e38", b"v inf -inf 0"])
    elif choice == "mtllib":
        i = 0
        ls.insert(0, b"usemtl " + rng.choice([b"a", b"x" * 5000]))
        ls.insert(0, b"mtllib " + rng.choice([b"/dev/zero", b"@FIFO@", b"@DIR@", b"missing.mtl", b"x" * 5000]))
    elif choice == "unknown":
        i = rng.randrange(len(ls))
        ls.insert(i, rng.choice([b"vt 1 2 3 4 5", b"vn nan", b"o", b"g", b"s off 1 2", b"#" * 10000, b"l 1 2 3",
                                b"p 1", b"curv 0 1 1 2", b"\x00\x00"]))
    elif choice == "faces_only":
        i = 0
        ls = [l for l in ls if not l.startswith(b"v ")]
    else:
        i = rng.choice(face_lines) if face_lines else 0
        if face_lines:
            ls[i] = b"f 0 0 0"
    log.append("obj %s: line %d is now %s" % (choice, i + 1, short(ls[i], 80) if i < len(ls) else "(none)"))
    return b"\n".join(ls)


def m_xml(rng, data, log):
    choice = rng.choice(["deep", "count", "stride", "delete_elem", "dup_elem", "entities", "floats", "deep_text",
                         "init_from"])
    text = data
    if choice == "deep":
        n = rng.choice([300, 5000, 20000, 100000])
        elem = rng.choice([b"node", b"extra", b"technique", b"x"])
        m = re.search(rb"<node[^>]*>", text)
        at = m.end() if m else text.find(b"<library_visual_scenes")
        if at < 0:
            at = len(text) // 2
        inner = b"".join(b"<%s id=\"d%d\">" % (elem, k) if elem == b"node" else b"<%s>" % elem for k in range(n))
        inner += b"</%s>" % elem * n
        log.append("collada: %d nested <%s> elements" % (n, elem.decode()))
        return text[:at] + inner + text[at:]
    if choice == "count":
        ms = list(re.finditer(rb'count="(\d+)"', text))
        if ms:
            m = rng.choice(ms)
            v = rng.choice([b"0", b"-1", b"999999999", b"4294967295", b"18446744073709551615", b"1", b"nan"])
            log.append("collada: count=%s -> %s at byte %d" % (m.group(1).decode(), v.decode(), m.start()))
            return text[:m.start(1)] + v + text[m.end(1):]
    if choice == "stride":
        ms = list(re.finditer(rb'(stride|offset|set)="(\d+)"', text))
        if ms:
            m = rng.choice(ms)
            v = rng.choice([b"0", b"-1", b"999999", b"4294967295"])
            log.append("collada: %s=%s -> %s" % (m.group(1).decode(), m.group(2).decode(), v.decode()))
            return text[:m.start(2)] + v + text[m.end(2):]
    if choice in ("delete_elem", "dup_elem"):
        ms = list(re.finditer(rb"<(\w+)[^>/]*>.*?</\1>", text, re.S))
        if ms:
            m = rng.choice(ms)
            log.append("collada: %s <%s> at byte %d" % (choice, m.group(1).decode(), m.start()))
            if choice == "delete_elem":
                return text[:m.start()] + text[m.end():]
            return text[:m.end()] + m.group() + text[m.end():]
    if choice == "entities":
        n = rng.choice([5, 10])
        ents = b'<!ENTITY a0 "lol">' + b"".join(b'<!ENTITY a%d "%s">' % (k, (b"&a%d;" % (k - 1)) * 10) for k in range(1, n))
        decl_end = text.find(b"?>") + 2 if text.startswith(b"<?xml") else 0
        root = re.search(rb"<COLLADA", text)
        doctype = b"<!DOCTYPE COLLADA [" + ents + b"]>"
        log.append("collada: DOCTYPE with %d nested entities (billion laughs), used in <author>" % n)
        out = text[:decl_end] + doctype + text[decl_end:]
        return out.replace(b"<asset>", b"<asset><contributor><author>&a%d;</author></contributor>" % (n - 1), 1)
    if choice == "floats":
        ms = list(re.finditer(rb"<float_array[^>]*>", text))
        if ms:
            m = rng.choice(ms)
            end = text.find(b"</float_array>", m.end())
            v = rng.choice(EXTREMES).encode()
            body = text[m.end():end]
            nums = list(NUMBER_RE.finditer(body))
            if nums:
                if rng.random() < 0.3:
                    body = NUMBER_RE.sub(v, body)
                    log.append("collada: every float of a float_array -> %s" % v.decode())
                else:
                    k = rng.choice(nums)
                    body = body[:k.start()] + v + body[k.end():]
                    log.append("collada: one float %s -> %s" % (k.group().decode(), v.decode()))
                return text[:m.end()] + body + text[end:]
    if choice == "deep_text":
        log.append("collada: a 10 MB text node")
        return text.replace(b"<asset>", b"<asset><extra>" + b"y" * 10_000_000 + b"</extra>", 1)
    if choice == "init_from":
        log.append("collada: library_images with an image from a FIFO and /dev/zero")
        lib = b"<library_images><image id=\"i1\"><init_from>@FIFO@</init_from></image><image id=\"i2\"><init_from>/dev/zero</init_from></image></library_images>"
        return text.replace(b"<library_geometries>", lib + b"<library_geometries>", 1)
    return m_replace_number(rng, text, log)


def json_paths(obj, path=()):
    """Every (path, value) in a decoded JSON document."""
    yield path, obj
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from json_paths(v, path + (k,))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from json_paths(v, path + (i,))


def json_set(obj, path, value):
    for p in path[:-1]:
        obj = obj[p]
    obj[path[-1]] = value


def json_del(obj, path):
    for p in path[:-1]:
        obj = obj[p]
    del obj[path[-1]]


def m_gltf_doc(rng, doc, log):
    """Mutates a decoded glTF document in place; returns a raw JSON text when it must be written
    by hand (deep nesting), else None."""
    choice = rng.choice(["number", "number", "number", "delete", "chain", "cycle", "child_oob", "uri", "deep_json",
                         "type", "accessor", "scene"])
    if choice == "number":
        nums = [(p, v) for p, v in json_paths(doc) if isinstance(v, (int, float)) and not isinstance(v, bool) and p]
        p, v = rng.choice(nums)
        new = rng.choice([0, -1, 1e6, 1e38, 1e308, -1e308, 2**63 - 1, 2**64, 820000, 1e15, 2**32 - 1, 2**31, 1.5])
        json_set(doc, p, new)
        log.append("gltf: %s %r -> %r" % ("/".join(map(str, p)), v, new))
    elif choice == "delete":
        paths = [p for p, _ in json_paths(doc) if p]
        p = rng.choice(paths)
        json_del(doc, p)
        log.append("gltf: delete %s" % "/".join(map(str, p)))
    elif choice == "chain":
        n = rng.choice([257, 300, 5000, 20000, 100000])
        base = len(doc["nodes"])
        doc["nodes"][0].setdefault("children", []).append(base)
        for k in range(n):
            node = {"children": [base + k + 1]} if k < n - 1 else {"mesh": 0}
            doc["nodes"].append(node)
        log.append("gltf: a chain of %d nested nodes under node 0" % n)
    elif choice == "cycle":
        doc["nodes"].append({"children": [len(doc["nodes"])]}) if rng.random() < 0.5 else None
        doc["nodes"][0]["children"] = [0] if rng.random() < 0.5 else [len(doc["nodes"]) - 1]
        doc["nodes"][-1]["children"] = [0]
        log.append("gltf: a cycle in the node children")
    elif choice == "child_oob":
        doc["nodes"][0]["children"] = [rng.choice([1, 999999, -1, 2**31, 2**32])]
        log.append("gltf: node 0 children -> %r" % doc["nodes"][0]["children"])
    elif choice == "uri":
        uri = rng.choice(["/dev/zero", "@FIFO@", "@DIR@", "missing.bin", "data:application/octet-stream;base64,!!!!",
                          "data:application/octet-stream;base64,", "file:///dev/zero", "../../../../../dev/zero",
                          "x" * 10000, "data:,"])
        doc["buffers"][0]["uri"] = uri
        log.append("gltf: buffer uri -> %s" % short(uri, 40))
    elif choice == "deep_json":
        n = rng.choice([1000, 10000, 100000, 1000000])
        text = json.dumps(doc).encode()
        deep = b'"extras":' + b"[" * n + b"]" * n + b","
        log.append("gltf: extras of %d nested arrays" % n)
        return b"{" + deep + text[1:]
    elif choice == "type":
        paths = [p for p, _ in json_paths(doc) if p]
        p = rng.choice(paths)
        new = rng.choice(["str", None, True, [], {}, [1, [2]], -0.0])
        json_set(doc, p, new)
        log.append("gltf: %s -> %r" % ("/".join(map(str, p)), new))
    elif choice == "accessor":
        acc = rng.choice(doc["accessors"])
        key, new = rng.choice([("count", 2**31), ("count", 0), ("count", 10**9), ("byteOffset", 2**31), ("componentType", 5130),
                               ("componentType", 1), ("type", "MAT4"), ("type", "SCALAR"), ("bufferView", 99),
                               ("max", [1e308, 1e308, 1e308]), ("min", ["a"]), ("normalized", "yes")])
        acc[key] = new
        log.append("gltf: accessor %s -> %r" % (key, new))
    else:
        doc["scene"] = rng.choice([1, -1, 2**31, 99])
        log.append("gltf: scene -> %r" % doc["scene"])
    return None


def glb_pack(json_bytes, bin_bytes):
    json_bytes += b" " * (-len(json_bytes) % 4)
    bin_bytes += b"\0" * (-len(bin_bytes) % 4)
    chunks = struct.pack("<II", len(json_bytes), 0x4E4F534A) + json_bytes
    if bin_bytes:
        chunks += struct.pack("<II", len(bin_bytes), 0x004E4942) + bin_bytes
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


def glb_unpack(data):
    jlen = struct.unpack_from("<I", data, 12)[0]
    js = data[20:20 + jlen]
    rest = data[20 + jlen:]
    binb = rest[8:8 + struct.unpack_from("<I", rest, 0)[0]] if len(rest) >= 8 else b""
    return js, binb


def m_glb_header(rng, data, log):
    b = bytearray(data) + bytearray(max(0, 20 - len(data)))  # a file cut short gets its header back
    field = rng.choice([("version", 4), ("length", 8), ("json chunk length", 12), ("json chunk type", 16)])
    v = rng.choice(EXTREME_U32)
    struct.pack_into("<I", b, field[1], v)
    log.append("glb: %s -> %d" % (field[0], v))
    return bytes(b)


# Replay (.rlr) and ghost (.rlg): decoded into fields, edited, encoded again with the checksum
# recomputed, so that the decoder's semantic checks are reached, not only the checksum.


class Cursor:
    def __init__(self, data, at):
        self.d, self.at = data, at

    def take(self, fmt):
        v = struct.unpack_from(fmt, self.d, self.at)
        self.at += struct.calcsize(fmt)
        return v[0]

    def str(self):
        n = self.take("<I")
        s = self.d[self.at:self.at + n]
        self.at += n
        return s


def parse_replay(data):
    c = Cursor(data, 8)
    r = {"version": c.take("<I")}
    r["track"] = c.str()
    r["track_hash"] = c.take("<Q")
    r["car"] = c.str()
    r["car_toml"] = c.str()
    r["model"] = c.str()
    r["laps"] = c.take("<i")
    r["cars"] = c.take("<i")
    r["tick_hz"] = c.take("<i")
    r["rolling"] = c.take("<B")
    r["ending"] = c.take("<B") if r["version"] >= 2 else None
    r["seed"] = c.take("<Q")
    r["ticks"] = c.take("<Q")
    start = c.at
    floats = []  # (offset into inputs, which) of every float in the inputs
    flag_offsets = []
    for _ in range(r["ticks"] * r["cars"]):
        flag_offsets.append(c.at - start)
        flags = c.take("<B")
        for bit in range(4):
            if flags & (1 << bit):
                floats.append(c.at - start)
                c.at += 4
    r["inputs"] = bytearray(data[start:c.at])
    r["float_offsets"] = floats
    r["flag_offsets"] = flag_offsets
    r["state_hash"] = c.take("<Q")
    r["lap_times"] = []
    for _ in range(r["cars"]):
        n = c.take("<I")
        r["lap_times"].append([c.take("<d") for _ in range(n)])
    r["checksum"] = c.take("<Q")
    return r


def encode_replay(r, checksum=True):
    out = bytearray(b"RLREPLAY")
    out += struct.pack("<I", r["version"] & 0xFFFFFFFF)
    for key in ("track",):
        out += struct.pack("<I", len(r[key])) + r[key]
    out += struct.pack("<Q", r["track_hash"] & (2**64 - 1))
    for key in ("car", "car_toml", "model"):
        out += struct.pack("<I", len(r[key])) + r[key]
    for key in ("laps", "cars", "tick_hz"):
        out += struct.pack("<I", r[key] & 0xFFFFFFFF)
    out += struct.pack("<B", r["rolling"] & 0xFF)
    if r["ending"] is not None:
        out += struct.pack("<B", r["ending"] & 0xFF)
    out += struct.pack("<QQ", r["seed"] & (2**64 - 1), r["ticks"] & (2**64 - 1))
    out += r["inputs"]
    out += struct.pack("<Q", r["state_hash"] & (2**64 - 1))
    for laps in r["lap_times"]:
        out += struct.pack("<I", len(laps) & 0xFFFFFFFF)
        for t in laps:
            out += struct.pack("<d", t)
    out += struct.pack("<Q", fnv1a64(out) if checksum else r["checksum"])
    return bytes(out)


def m_replay(rng, data, log, ctx):
    r = parse_replay(data)
    choice = rng.choice(["raw", "raw_rechecksum", "int", "int", "int", "string", "string", "car_toml", "car_toml",
                         "input_float", "input_float", "input_flags", "lap_times", "version", "trailing"])
    if choice == "raw":
        return mutate_with(rng, data, BYTE_MUTATORS, log)
    if choice == "raw_rechecksum":
        body = bytearray(data[:-8])
        for _ in range(rng.choice([1, 1, 2, 4])):
            i = rng.randrange(8, len(body))
            bit = rng.randrange(8)
            body[i] ^= 1 << bit
            log.append("replay: flip bit %d of byte %d, checksum recomputed" % (bit, i))
        return bytes(body) + struct.pack("<Q", fnv1a64(body))
    if choice == "int":
        key = rng.choice(["laps", "cars", "tick_hz", "rolling", "ending", "seed", "ticks", "state_hash", "track_hash"])
        ticks = r["ticks"]
        values = {
            "laps": [0, -1, 2, 3, 1000, 1001, 2**31 - 1, -(2**31)],
            "cars": [0, -1, 2, 64, 65, 2**31 - 1],
            "tick_hz": [0, -1, 1, 30, 60, 119, 121, 240, 1000, 100000, 100001],
            "rolling": [1, 2, 255],
            "ending": [1, 2, 255],
            "seed": [1, 2**64 - 1, rng.getrandbits(64)],
            "ticks": [0, 1, ticks - 1, ticks + 1, ticks // 2, ticks * 2, 2**63 - 1, 2**64 - 1, 2**32],
            "state_hash": [0, rng.getrandbits(64)],
            "track_hash": [0, rng.getrandbits(64)],
        }[key]
        old = r[key]
        r[key] = rng.choice(values)
        if key == "ending" and r["ending"] is None:
            r["ending"] = 0
        log.append("replay: %s %s -> %s, checksum recomputed" % (key, old, r[key]))
        return encode_replay(r)
    if choice == "string":
        key = rng.choice(["track", "track", "car", "model"])
        values = [b"", b"nonexistent", b"/dev/zero", b"@FIFO@", b"@DIR@", b"greeble_city", b"../../../../etc/passwd",
                  b"A" * 100000, b"\xff\xfe", b"Short Loop\n2nd line", b"sim\x00", b"classic", b"bogus", b"data/tracks/"]
        if key == "track":
            values += [b"@MUTATED_TRACK@"] * 4
        new = rng.choice(values)
        log.append("replay: %s -> %s, checksum recomputed" % (key, short(new, 40)))
        r[key] = new
        if new == b"@MUTATED_TRACK@":
            # A copy of the spec, mutated: the replay then names a damaged track (hash mismatch or
            # parse error). With the hash updated to match, the damaged spec itself is loaded.
            spec = read(ctx["short_loop"])
            spec2 = mutate_with(rng, spec, TOML_MUTATORS, log)
            ctx["extra_files"]["mutated_track.toml"] = spec2
            if rng.random() < 0.7:
                r["track_hash"] = fnv1a64(spec2)
                log.append("replay: track_hash set to the mutated spec's")
        return encode_replay(r)
    if choice == "car_toml":
        sub = []
        r["car_toml"] = mutate_with(rng, r["car_toml"], TOML_MUTATORS, sub)
        log.extend("replay: car_toml: " + s for s in sub)
        log.append("replay: checksum recomputed")
        return encode_replay(r)
    if choice == "input_float":
        if not r["float_offsets"]:
            return encode_replay(r)
        n = rng.choice([1, 1, 10, 1000])
        value = rng.choice(EXTREME_FLOATS)
        for _ in range(n):
            off = rng.choice(r["float_offsets"])
            struct.pack_into("<f", r["inputs"], off, value)
        log.append("replay: %d input floats -> %r, checksum recomputed" % (n, value))
        return encode_replay(r)
    if choice == "input_flags":
        off = rng.choice(r["flag_offsets"])
        old = r["inputs"][off]
        # Gear bits 5..7 only (the stream's length stays the same), or any bit.
        new = (old & 0x1F) | (rng.choice([6, 7, 5, 4]) << 5) if rng.random() < 0.7 else old ^ (1 << rng.randrange(8))
        r["inputs"][off] = new
        log.append("replay: input flags at input byte %d 0x%02x -> 0x%02x, checksum recomputed" % (off, old, new))
        return encode_replay(r)
    if choice == "lap_times":
        car = rng.randrange(len(r["lap_times"]))
        if rng.random() < 0.5 or not r["lap_times"][car]:
            r["lap_times"][car] = [1.0] * rng.choice([0, 2, r["laps"] + 1, 1000])
            log.append("replay: car %d lap time count -> %d" % (car, len(r["lap_times"][car])))
        else:
            v = rng.choice(EXTREME_DOUBLES)
            r["lap_times"][car][0] = v
            log.append("replay: car %d lap 1 time -> %r" % (car, v))
        log.append("replay: checksum recomputed")
        return encode_replay(r)
    if choice == "version":
        v = rng.choice([0, 1, 3, 2**32 - 1])
        if v == 1 and rng.random() < 0.5:
            r["version"], r["ending"] = 1, None
            log.append("replay: written as a version 1 file (no ending byte), checksum recomputed")
        else:
            r["version"] = v
            log.append("replay: format version -> %d, checksum recomputed" % v)
        return encode_replay(r)
    junk = rng.choice([b"\0", b"\0" * 8, b"garbage"])
    log.append("replay: %d bytes after the checksum" % len(junk))
    return data + junk


GHOST_FLOATS = ["t_s", "distance_m", "x", "y", "z", "qx", "qy", "qz", "qw", "speed_kmh", "rpm", "throttle", "brake",
                "lat_g", "long_g", "slip_angle_deg", "slip_ratio"]


def encode_ghost(g):
    out = bytearray(b"RLGHOST\0") + struct.pack("<I", g["version"])
    for key in ("track", "driver", "car", "model", "date"):
        out += struct.pack("<I", len(g[key])) + g[key]
    out += struct.pack("<Qd", g["track_hash"] & (2**64 - 1), g["lap_s"])
    out += struct.pack("<I", (len(g["samples"]) if g.get("count") is None else g["count"]) & 0xFFFFFFFF)
    for s in g["samples"]:
        out += struct.pack("<17f", *s)
    return bytes(out)


def parse_ghost(data):
    c = Cursor(data, 8)
    g = {"version": c.take("<I")}
    for key in ("track", "driver", "car", "model", "date"):
        g[key] = c.str()
    g["track_hash"] = c.take("<Q")
    g["lap_s"] = c.take("<d")
    n = c.take("<I")
    g["samples"] = [list(struct.unpack_from("<17f", data, c.at + 68 * i)) for i in range(n)]
    g["count"] = None
    return g


def m_ghost(rng, data, log, ctx):
    g = parse_ghost(data)
    choice = rng.choice(["raw", "raw", "string", "track_hash", "lap_s", "count", "sample", "sample", "sample",
                         "quaternion", "times", "distances", "version", "few"])
    if choice == "raw":
        return mutate_with(rng, data, BYTE_MUTATORS, log)
    if choice == "string":
        key = rng.choice(["track", "driver", "car", "model", "date"])
        new = rng.choice([b"", b"Other Track", b"A" * 100000, b"\xff\xfe", b"Short Loop\nsecond", b"\x1b[2J", b"x\x00y",
                          b"9999-99-99T99:99:99Z"])
        log.append("ghost: %s -> %s" % (key, short(new, 40)))
        g[key] = new
    elif choice == "track_hash":
        g["track_hash"] = rng.choice([0, rng.getrandbits(64)])
        log.append("ghost: track_hash -> %x" % g["track_hash"])
    elif choice == "lap_s":
        g["lap_s"] = rng.choice(EXTREME_DOUBLES)
        log.append("ghost: lap_s -> %r" % g["lap_s"])
    elif choice == "count":
        g["count"] = rng.choice([0, 1, 2, len(g["samples"]) - 1, len(g["samples"]) + 1, 216000, 216001, 2**32 - 1])
        log.append("ghost: sample count %d -> %d (samples unchanged)" % (len(g["samples"]), g["count"]))
    elif choice == "sample":
        n = rng.choice([1, 1, 100, len(g["samples"])])
        field = rng.randrange(17)
        value = rng.choice(EXTREME_FLOATS)
        for _ in range(n):
            g["samples"][rng.randrange(len(g["samples"]))][field] = value
        log.append("ghost: %s of %d samples -> %r" % (GHOST_FLOATS[field], n, value))
    elif choice == "quaternion":
        scale = rng.choice([1.0004, 0.9996, 0.0, 1e19, -1.0])
        for s in g["samples"]:
            for k in range(5, 9):
                s[k] *= scale
        log.append("ghost: every orientation quaternion scaled by %r" % scale)
    elif choice == "times":
        how = rng.choice(["reverse", "same", "swap", "huge"])
        ts = [s[0] for s in g["samples"]]
        if how == "reverse":
            ts = ts[::-1]
        elif how == "same":
            ts = [ts[0]] * len(ts)
        elif how == "swap":
            i = rng.randrange(len(ts) - 1)
            ts[i], ts[i + 1] = ts[i + 1], ts[i]
        else:
            ts = [t * 1e30 for t in ts]
        for s, t in zip(g["samples"], ts):
            s[0] = t
        log.append("ghost: sample times %s" % how)
    elif choice == "distances":
        how = rng.choice(["reverse", "same", "negative"])
        ds = [s[1] for s in g["samples"]]
        ds = ds[::-1] if how == "reverse" else [ds[0]] * len(ds) if how == "same" else [-d for d in ds]
        for s, d in zip(g["samples"], ds):
            s[1] = d
        log.append("ghost: sample distances %s" % how)
    elif choice == "version":
        g["version"] = rng.choice([0, 2, 2**32 - 1])
        log.append("ghost: format version -> %d" % g["version"])
    else:
        n = rng.choice([0, 1, 2, 3])
        g["samples"] = g["samples"][:n]
        log.append("ghost: only %d samples (count consistent)" % n)
    return encode_ghost(g)


# Records database: edited through SQLite itself (rows, schema, pragmas), or as bytes.


def m_sqlite(rng, path, log, ctx):
    choice = rng.choice(["row", "row", "row", "type", "schema", "user_version", "many", "trigger", "header", "pages",
                         "sidecar", "sectors"])
    if choice in ("header", "pages"):
        data = bytearray(read(path))
        if choice == "header":
            off, size, name = rng.choice([(16, 2, "page size"), (18, 1, "write version"), (19, 1, "read version"),
                                          (20, 1, "reserved bytes"), (28, 4, "page count"), (32, 4, "freelist trunk"),
                                          (36, 4, "freelist count"), (44, 4, "schema format"), (56, 4, "text encoding"),
                                          (60, 4, "user_version"), (24, 4, "change counter")])
            v = rng.choice([0, 1, 2, 3, 255, 65535, 0xFFFFFFFF, 0x7FFFFFFF, 512])
            data[off:off + size] = (v & ((1 << (8 * size)) - 1)).to_bytes(size, "big")
            log.append("sqlite header: %s (byte %d) -> %d" % (name, off, v))
        else:
            page = 4096 if len(data) >= 8192 else 1024
            p = rng.randrange(1, max(len(data) // page, 2))
            n = rng.choice([1, 8, 64])
            for _ in range(n):
                i = p * page + rng.randrange(page)
                if i < len(data):
                    data[i] ^= 1 << rng.randrange(8)
            log.append("sqlite: %d bit flips in page %d" % (n, p + 1))
        write(path, bytes(data))
        return
    if choice == "sidecar":
        side = path + rng.choice(["-wal", "-shm", "-journal"])
        what = rng.choice(["garbage", "fifo", "dir", "zero_symlink"])
        if what == "garbage":
            write(side, bytes(rng.randrange(256) for _ in range(rng.choice([32, 4096, 40000]))))
        elif what == "fifo":
            os.mkfifo(side)
        elif what == "dir":
            os.mkdir(side)
        else:
            os.symlink("/dev/zero", side)
        log.append("sqlite: %s beside the database is %s" % (os.path.basename(side), what))
        return
    db = sqlite3.connect(path, isolation_level=None)
    try:
        db.execute("PRAGMA ignore_check_constraints = ON")
        db.execute("PRAGMA foreign_keys = OFF")
        if choice == "row":
            col = rng.choice(["driver", "car", "model", "setup_hash", "modified", "track", "lap", "lap_s", "wall_hits",
                              "date", "id"])
            value = rng.choice([0, -1, 1e6, 1e38, 1e308, -1e308, float("inf"), float("-inf"), 2**63 - 1, -(2**63), 820000,
                                1e15, "", "x" * 1000000, "\u00e9\u0000\u202e", b"\xff\xfe", "nan", "Short Loop",
                                "0xZZ", "2026-13-45T99:99:99Z", 7, 2.5])
            where = rng.choice(["", " WHERE id = (SELECT min(id) FROM laps)"])
            db.execute("UPDATE OR IGNORE laps SET %s = ?%s" % (col, where), (value,))
            log.append("sqlite: UPDATE laps SET %s = %s%s" % (col, short(repr(value), 40), where))
        elif choice == "type":
            col = rng.choice(["lap_s", "modified", "lap", "wall_hits", "driver", "setup_hash"])
            db.execute("UPDATE laps SET %s = ?" % col, (rng.choice([b"\x00\x01", "text", 3.5, None]),))
            log.append("sqlite: a value of another type in laps.%s" % col)
        elif choice == "sectors":
            what = rng.choice(["nan", "orphan", "many", "negative", "delete", "dup_index"])
            if what == "nan":
                db.execute("UPDATE sectors SET time_s = ?", (rng.choice([float("inf"), -1e308, 1e308, "x"]),))
            elif what == "orphan":
                db.execute("INSERT INTO sectors VALUES (999999, 0, 1.0)")
            elif what == "many":
                db.executemany("INSERT OR IGNORE INTO sectors VALUES ((SELECT min(id) FROM laps), ?, 1.0)",
                               [(k,) for k in range(3, 10003)])
            elif what == "negative":
                db.execute("UPDATE sectors SET sector = -sector - 1")
            elif what == "delete":
                db.execute("DELETE FROM sectors")
            else:
                db.execute("UPDATE sectors SET sector = 2147483647 WHERE rowid = (SELECT min(rowid) FROM sectors)")
            log.append("sqlite: sectors %s" % what)
        elif choice == "schema":
            what = rng.choice(["drop_sectors", "drop_laps", "drop_index", "extra_table", "rename_col", "add_col",
                               "view", "writable_schema"])
            sql = {
                "drop_sectors": "DROP TABLE sectors",
                "drop_laps": "DROP TABLE laps",
                "drop_index": "DROP INDEX laps_by_track_time",
                "extra_table": "CREATE TABLE other (x)",
                "rename_col": "ALTER TABLE laps RENAME COLUMN lap_s TO lap_seconds",
                "add_col": "ALTER TABLE laps ADD COLUMN extra TEXT",
                "view": "CREATE VIEW v AS SELECT * FROM laps",
            }.get(what)
            if sql:
                db.execute(sql)
            else:
                db.execute("PRAGMA writable_schema = ON")
                db.execute("UPDATE sqlite_master SET sql = replace(sql, 'REAL NOT NULL', 'TEXT') WHERE name = 'laps'")
                db.execute("PRAGMA writable_schema = OFF")
            log.append("sqlite: schema %s" % what)
        elif choice == "user_version":
            v = rng.choice([0, 2, -1, 2**31 - 1, 1000])
            db.execute("PRAGMA user_version = %d" % v)
            log.append("sqlite: user_version -> %d" % v)
        elif choice == "many":
            n = rng.choice([1000, 50000])
            db.execute("BEGIN")
            db.executemany("INSERT INTO laps (driver, car, model, setup_hash, modified, track, lap, lap_s, wall_hits, date) "
                           "VALUES (?, 'audi_r8', 'sim', '0x0000000000000000', 0, 'Short Loop', 1, ?, 0, "
                           "'2026-01-01T00:00:00Z')", [("D%d" % k, 20 + k * 1e-3) for k in range(n)])
            db.execute("COMMIT")
            log.append("sqlite: %d more laps" % n)
        else:
            # (Not a trigger that deletes laps: that loss would be the file's own instruction.)
            what = rng.choice(["abort", "recursive"])
            body = {"abort": "SELECT RAISE(ABORT, 'nope')",
                    "recursive": "INSERT INTO laps SELECT NULL, driver, car, model, setup_hash, modified, track, lap, "
                                 "lap_s, wall_hits, date FROM laps LIMIT 1"}[what]
            db.execute("PRAGMA recursive_triggers = ON")
            db.execute("CREATE TRIGGER t AFTER INSERT ON laps BEGIN %s; END" % body)
            log.append("sqlite: trigger on insert: %s" % what)
    except sqlite3.Error as e:
        log.append("sqlite: (the edit failed: %s)" % e)
    finally:
        db.close()
    for side in ("-wal", "-shm"):
        if os.path.exists(path + side) and choice != "sidecar":
            # Leave the main file self-contained (the edit is checkpointed on close).
            pass


# ---------------------------------------------------------------------------------------------
# Replacing the file with something that is not a regular file

SPECIALS = ["fifo", "directory", "dev_zero", "dev_null", "unreadable", "dangling_symlink", "symlink_loop", "empty",
            "sparse_huge"]


def apply_special(rng, path, seed_bytes, log):
    what = rng.choice(SPECIALS)
    if os.path.lexists(path):
        if os.path.isdir(path) and not os.path.islink(path):
            shutil.rmtree(path)
        else:
            os.unlink(path)
    if what == "fifo":
        os.mkfifo(path)
    elif what == "directory":
        os.mkdir(path)
    elif what == "dev_zero":
        os.symlink("/dev/zero", path)
    elif what == "dev_null":
        os.symlink("/dev/null", path)
    elif what == "unreadable":
        write(path, seed_bytes)
        os.chmod(path, 0)
    elif what == "dangling_symlink":
        os.symlink(path + ".missing", path)
    elif what == "symlink_loop":
        os.symlink(os.path.basename(path), path)
    elif what == "empty":
        write(path, b"")
    else:
        write(path, seed_bytes)
        os.truncate(path, 300 << 20)
    log.append("file replaced: %s" % what)
    return what


# ---------------------------------------------------------------------------------------------
# Seeds


def run_quiet(cmd, env, cwd):
    p = subprocess.run(cmd, env=env, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, timeout=300)
    if p.returncode != 0:
        raise SystemExit("mutate: seed command failed (%d): %s\n%s" % (p.returncode, " ".join(cmd),
                                                                       p.stderr.decode(errors="replace")))
    return p


def road_from_centerline(csv_bytes):
    pts = []
    for line in csv_bytes.decode().splitlines()[1:]:
        f = line.split(",")
        if len(f) >= 6:
            pts.append((float(f[1]), float(f[2]), float(f[3]), float(f[5])))
    verts, tris = [], []
    n = len(pts)
    for i, (x, y, z, hw) in enumerate(pts):
        nx, ny = pts[(i + 1) % n][0] - pts[i - 1][0], pts[(i + 1) % n][1] - pts[i - 1][1]
        L = (nx * nx + ny * ny) ** 0.5 or 1.0
        lx, ly = -ny / L, nx / L
        w = hw + 1.0
        verts.append((x + lx * w, y + ly * w, z))
        verts.append((x - lx * w, y - ly * w, z))
    for i in range(n):
        a, b, c, d = 2 * i, 2 * i + 1, 2 * ((i + 1) % n), 2 * ((i + 1) % n) + 1
        tris.append((a, b, c))
        tris.append((b, d, c))
    return pts, verts, tris


def gltf_doc(verts, tris, uri):
    pos = b"".join(struct.pack("<3f", *v) for v in verts)
    idx = b"".join(struct.pack("<3I", *t) for t in tris)
    mins = [min(v[k] for v in verts) for k in range(3)]
    maxs = [max(v[k] for v in verts) for k in range(3)]
    binb = pos + idx
    doc = {
        "asset": {"version": "2.0", "generator": "redline scripts/mutation"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "road", "mesh": 0, "translation": [0.0, 0.0, 0.0]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(verts), "type": "VEC3", "min": mins, "max": maxs},
            {"bufferView": 1, "componentType": 5125, "count": 3 * len(tris), "type": "SCALAR"},
        ],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
                        {"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx), "target": 34963}],
        "buffers": [{"byteLength": len(binb)}],
    }
    if uri:
        doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(binb).decode()
    return doc, binb


SETTINGS_SEED = """# Redline settings. Written by the game; edits are kept. See README, "Controls".
units = "kmh"
driver_name = "Tester"

[display]
width = 320
height = 200
fullscreen = false
vsync = false
frame_cap_hz = 0

[controls.steer_axis]
deadzone = 0.050000000000000003
saturation = 1
gamma = 1
inverted = false

[controls.throttle_axis]
deadzone = 0
saturation = 1
gamma = 1
inverted = false

[controls.brake_axis]
deadzone = 0
saturation = 1
gamma = 1
inverted = false

[controls.clutch_axis]
deadzone = 0
saturation = 1
gamma = 1
inverted = false

[controls.keyboard]
steer_rate_per_s = 3
steer_return_per_s = 6
pedal_rate_per_s = 5
pedal_release_per_s = 8

[controls.bindings]
steer_left = ["key:Left", "key:A", "axis:leftx-"]
steer_right = ["key:Right", "key:D", "axis:leftx+"]
throttle = ["key:Up", "key:W", "axis:righttrigger+"]
brake = ["key:Down", "key:S", "axis:lefttrigger+"]
clutch = ["key:Left Shift", "button:leftstick"]
handbrake = ["key:Space", "button:b"]
gear_up = ["key:E", "key:X", "button:rightshoulder"]
gear_down = ["key:Q", "key:Z", "button:leftshoulder"]
reverse = ["key:R", "button:x"]
neutral = ["key:N", "button:dpdown"]
camera = ["key:C", "button:y"]
reset_car = ["key:Backspace", "button:back"]
pause = ["key:Escape", "button:start"]
forward = ["key:F", "button:dpup"]

[feedback]
gain = 1
lateral = 1
aligning = 1
throttle = 0.5
collision = 1
rumble = 1
device = "auto"

[audio]
master = 0.80000000000000004
engine = 1
tires = 1
wind = 1
effects = 1
"""


def make_seeds(binary, out):
    seeds = os.path.join(out, "seeds")
    if os.path.isdir(seeds):
        shutil.rmtree(seeds)
    os.makedirs(seeds)
    env = base_env(os.path.join(seeds, "home"))
    os.makedirs(env["HOME"])
    shutil.copy(os.path.join(REPO, "data/cars/audi_r8.toml"), seeds)
    for name in os.listdir(os.path.join(REPO, "data/tracks")):
        shutil.copy(os.path.join(REPO, "data/tracks", name), seeds)
    sl = os.path.join(seeds, "short_loop.toml")
    shutil.copy(os.path.join(REPO, "tests/data/tracks/short_loop.toml"), sl)
    # Meshes and the centerline, as `track build` writes them.
    built = os.path.join(seeds, "built")
    run_quiet([binary, "track", "build", sl, "--out", built], env, seeds)
    csv = read(os.path.join(built, "centerline.csv"))
    pts, verts, tris = road_from_centerline(csv)
    with open(os.path.join(built, "road.obj"), "w") as f:
        f.write("# A road strip from centerline.csv (scripts/mutation)\no road\n")
        f.writelines("v %.4f %.4f %.4f\n" % v for v in verts)
        f.writelines("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in tris)
    doc, _ = gltf_doc(verts, tris, uri=True)
    write(os.path.join(built, "road.gltf"), json.dumps(doc).encode())
    doc, binb = gltf_doc(verts, tris, uri=False)
    write(os.path.join(built, "road.glb"), glb_pack(json.dumps(doc).encode(), binb))
    head = '[track]\nname = "Short Loop"\nroad_width_m = 14\nwall_height_m = 3\nsectors = 3\n'
    specs = {
        "spec_obj.toml": 'collision_mesh = "road.obj"\nvisual_mesh = "visual.obj"\ncenterline = "centerline.csv"\n',
        "spec_gltf.toml": 'collision_mesh = "road.gltf"\nvisual_mesh = "road.gltf"\ncenterline = "centerline.csv"\n',
        "spec_glb.toml": 'collision_mesh = "road.glb"\ncenterline = "centerline.csv"\n',
    }
    for name, body in specs.items():
        with open(os.path.join(built, name), "w") as f:
            f.write(head + body)
    # Settings: the game's own format (settings_file.cpp), a driver name so `play` does not wait
    # for one, and a small window so that a few frames are cheap.
    with open(os.path.join(seeds, "settings.toml"), "w") as f:
        f.write(SETTINGS_SEED)
    # A replay and a records database, made by the binary.
    run_quiet([binary, "drive", "--laps", "1", "--track", sl, "--record", os.path.join(seeds, "sl.rlr"),
               "--db", os.path.join(seeds, "scratch.db")], env, seeds)
    run_quiet([binary, "drive", "--laps", "1", "--cars", "2", "--track", sl, "--record",
               os.path.join(seeds, "sl2.rlr"), "--db", os.path.join(seeds, "scratch.db")], env, seeds)
    db = os.path.join(seeds, "records.db")
    for name in ("Alice", "Bob"):
        run_quiet([binary, "drive", "--laps", "1", "--track", sl, "--db", db, "--name", name], env, seeds)
    c = sqlite3.connect(db)
    c.execute("PRAGMA wal_checkpoint(TRUNCATE)")
    c.close()
    # A ghost: `play` writes one only when a lap is driven in the window (no headless way), so it
    # is encoded here from the format in ghost_file.h / docs/design.md "Ghosts": the lap along the
    # built centerline at 30 m/s, 60 Hz, heading-aligned unit quaternions.
    spec_hash = fnv1a64(read(sl))
    samples, t, dist = [], 0.0, 0.0
    import math
    n = len(pts)
    for i in range(n + 1):
        x, y, z, _ = pts[i % n]
        if i:
            px, py = pts[i - 1][0], pts[i - 1][1]
            dist += math.hypot(x - px, y - py)
        nx, ny = pts[(i + 1) % n][0] - x, pts[(i + 1) % n][1] - y
        yaw = math.atan2(ny, nx)
        t = dist / 30.0
        samples.append([t, dist, x, y, z + 0.5, 0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2), 108.0, 5000.0, 1.0, 0.0,
                        0.1, 0.0, 1.0, 0.02])
    ghost = {"version": 1, "track": b"Short Loop", "driver": b"Ghosty", "car": b"audi_r8", "model": b"sim",
             "date": b"2026-12-20T12:00:00Z", "track_hash": spec_hash, "lap_s": t, "samples": samples, "count": None}
    write(os.path.join(seeds, "short_loop.rlg"), encode_ghost(ghost))
    for root, dirs, files in os.walk(seeds):
        os.chmod(root, 0o755)
        for fname in files:
            os.chmod(os.path.join(root, fname), 0o644)
    return seeds


# ---------------------------------------------------------------------------------------------
# Kinds: the files each run gets, which one is mutated, how, and the command


def base_env(home):
    env = {"PATH": "/usr/local/bin:/usr/bin:/bin", "HOME": home, "LANG": "C.UTF-8",
           "XDG_DATA_HOME": os.path.join(home, "data"), "XDG_CONFIG_HOME": os.path.join(home, "config"),
           "XDG_RUNTIME_DIR": os.path.join(home, "run"), "SDL_VIDEODRIVER": "offscreen", "SDL_AUDIODRIVER": "dummy"}
    for k in ("ASAN_OPTIONS", "UBSAN_OPTIONS", "LSAN_OPTIONS", "REDLINE_DATA_DIR"):
        if k in os.environ:
            env[k] = os.environ[k]
    return env


def plan_run(kind, rng, seeds, scratch, baseline=False):
    """Makes the run's files in scratch and returns (target path, [command args], uses json,
    log of mutations, special replacement or None)."""
    log = []
    files = {}  # name in scratch -> seed path or bytes
    sl = os.path.join(seeds, "short_loop.toml")
    built = os.path.join(seeds, "built")
    ctx = {"short_loop": sl, "extra_files": {}}
    cmd_choice = rng.random()
    target_name = None
    spec_path = None
    mut = None  # function(rng, bytes, log) -> bytes

    if kind == "car":
        target_name = "car.toml"
        files[target_name] = os.path.join(seeds, "audi_r8.toml")
        mut = lambda r, d, l: mutate_with(r, d, TOML_MUTATORS, l)
        args = (["test", "brake", "--car", "@T", "--json"] if cmd_choice < 0.9 else
                ["drive", "--laps", "1", "--car", "@T", "--track", sl, "--json"])
    elif kind == "track":
        src = rng.choice(["greeble_city.toml", "hill_circuit.toml", "proving_ground.toml", "short_loop.toml"])
        target_name = src
        files[src] = os.path.join(seeds, src)
        files["hills.raw"] = os.path.join(seeds, "hills.raw")
        muts = TOML_MUTATORS + [m_toml_many_points, m_toml_many_points]
        mut = lambda r, d, l: mutate_with(r, d, muts, l)
        args = ["track", "info", "@T", "--json"] if cmd_choice < 0.85 else ["drive", "--laps", "1", "--track", "@T", "--json"]
    elif kind == "heightmap":
        target_name = "hills.raw"
        files["hill_circuit.toml"] = os.path.join(seeds, "hill_circuit.toml")
        files["hills.raw"] = os.path.join(seeds, "hills.raw")

        def mut(r, d, l):
            c = r.random()
            if c < 0.25:
                v = r.choice([b"\xff\xff", b"\x00\x00", b"\xff\x00"])
                l.append("heightmap: every sample %s" % v.hex())
                return v * (len(d) // 2)
            if c < 0.4:
                l.append("heightmap: alternating 0 and 65535 (a cliff every cell)")
                return b"\x00\x00\xff\xff" * (len(d) // 4) + d[len(d) // 4 * 4:]
            if c < 0.5:
                f = r.choice([2, 4])
                l.append("heightmap: %dx the bytes" % f)
                return d * f
            return mutate_with(r, d, BYTE_MUTATORS, l)
        spec_path = "hill_circuit.toml"
        args = ["track", "info", "@S", "--json"] if cmd_choice < 0.9 else ["drive", "--laps", "1", "--track", "@S", "--json"]
    elif kind in ("obj", "gltf", "collada", "centerline"):
        spec = {"obj": "spec_obj.toml", "gltf": rng.choice(["spec_gltf.toml", "spec_glb.toml"]),
                "collada": "track.toml", "centerline": "track.toml"}[kind]
        files[spec] = os.path.join(built, spec)
        needs = {"spec_obj.toml": ("road.obj", "visual.obj"), "spec_gltf.toml": ("road.gltf",),
                 "spec_glb.toml": ("road.glb",), "track.toml": ("collision.dae", "visual.obj")}[spec]
        for name in ("centerline.csv",) + needs:
            files[name] = os.path.join(built, name)
        if kind == "obj":
            target_name = "road.obj" if rng.random() < 0.6 else "visual.obj"
            mut = lambda r, d, l: mutate_with(r, d, TEXT_MUTATORS + [m_obj] * 4 + BYTE_MUTATORS[:3], l)
        elif kind == "gltf":
            target_name = "road.gltf" if spec == "spec_gltf.toml" else "road.glb"

            def mut(r, d, l):
                if r.random() < 0.2:
                    return mutate_with(r, d, BYTE_MUTATORS + ([m_glb_header] * 3 if target_name == "road.glb" else []), l)
                if target_name == "road.glb":
                    js, binb = glb_unpack(d)
                else:
                    js, binb = d, b""
                doc = json.loads(js)
                raw = m_gltf_doc(r, doc, l)
                text = raw if raw is not None else json.dumps(doc).encode()
                return glb_pack(text, binb) if target_name == "road.glb" else text
        elif kind == "collada":
            target_name = "collision.dae"
            mut = lambda r, d, l: mutate_with(r, d, [m_xml] * 6 + [m_replace_number] + BYTE_MUTATORS[:3], l)
        else:
            target_name = "centerline.csv"
            mut = lambda r, d, l: mutate_with(r, d, TEXT_MUTATORS + [m_csv] * 4 + [m_non_utf8], l)
        spec_path = spec
        args = (["track", "info", "@S", "--json"] if cmd_choice < (0.85 if kind == "centerline" else 0.9) else
                ["drive", "--laps", "1", "--track", "@S", "--json"])
    elif kind == "replay":
        target_name = "run.rlr"
        files[target_name] = os.path.join(seeds, "sl.rlr" if rng.random() < 0.75 else "sl2.rlr")
        mut = lambda r, d, l: m_replay(r, d, l, ctx)
        args = ["replay", "@T", "--json"]
    elif kind == "ghost":
        target_name = "home/data/redline/ghosts/short_loop.rlg"
        files[target_name] = os.path.join(seeds, "short_loop.rlg")
        files["home/config/redline/settings.toml"] = os.path.join(seeds, "settings.toml")
        mut = lambda r, d, l: m_ghost(r, d, l, ctx)
        args = ["play", "--frames", "3", "--track", sl, "--json"]
    elif kind in DB_KINDS:
        target_name = "records.db"
        files[target_name] = os.path.join(seeds, "records.db")
        mut = None
        args = (["leaderboard", "--db", "@T", "--track", sl, "--json"] if kind == "records" else
                ["drive", "--laps", "1", "--track", sl, "--db", "@T", "--json"])
    elif kind == "settings":
        target_name = "home/config/redline/settings.toml"
        files[target_name] = os.path.join(seeds, "settings.toml")
        mut = lambda r, d, l: mutate_with(r, d, TOML_MUTATORS, l)
        args = ["play", "--frames", "2", "--track", sl, "--json"]
    else:
        raise ValueError(kind)

    for name, src in files.items():
        dst = os.path.join(scratch, name)
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        shutil.copyfile(src, dst)
    target = os.path.join(scratch, target_name)
    seed_bytes = read(target)
    special = None
    if baseline:
        log.append("baseline: the seed, unmutated")
    elif rng.random() < 0.06:
        special = apply_special(rng, target, seed_bytes, log)
    elif kind in DB_KINDS:
        if rng.random() < 0.15:
            write(target, mutate_with(rng, seed_bytes, BYTE_MUTATORS, log))
        else:
            m_sqlite(rng, target, log, ctx)
    else:
        write(target, mut(rng, seed_bytes, log))
    # Placeholders some mutations use: a FIFO with no writer, a directory.
    data = read(target) if special is None and os.path.isfile(target) and not os.path.islink(target) else b""
    if ctx["extra_files"]:
        for name, body in ctx["extra_files"].items():
            write(os.path.join(scratch, name), body)
    if b"@FIFO@" in data or b"@DIR@" in data or b"@MUTATED_TRACK@" in data:
        fifo, dirp = os.path.join(scratch, "trap.fifo"), os.path.join(scratch, "trap.dir")
        os.mkfifo(fifo)
        os.mkdir(dirp)
        subs = [(b"@FIFO@", fifo.encode()), (b"@DIR@", dirp.encode()),
                (b"@MUTATED_TRACK@", os.path.join(scratch, "mutated_track.toml").encode())]

        def sub(b):
            for a, z in subs:
                b = b.replace(a, z)
            return b
        if kind == "replay":
            # Strings change length: decode, substitute, encode (the checksum is recomputed).
            r = parse_replay(data)
            for key in ("track", "car", "model"):
                r[key] = sub(r[key])
            data = encode_replay(r)
        elif target.endswith(".glb"):
            try:
                js, binb = glb_unpack(data)
                data = glb_pack(sub(js), binb)
            except struct.error:
                data = sub(data)
        else:
            data = sub(data)
        write(target, data)
    spec = os.path.join(scratch, spec_path) if spec_path else None
    args = [a.replace("@T", target) if a == "@T" else (spec if a == "@S" else a) for a in args]
    return target, args, "--json" in args, log, special


# ---------------------------------------------------------------------------------------------
# One run


def check_json(text):
    """Flags for a --json stdout: not one JSON document, NaN/Infinity, null lengths."""
    flags = []
    bad = []

    def constant(name):
        bad.append(name)
        return float("nan")
    try:
        doc = json.loads(text, parse_constant=constant)
    except ValueError as e:
        return ["json_invalid"], "not JSON: %s" % e
    if bad:
        flags.append("json_nan")
    detail = []
    for path, v in json_paths(doc):
        key = str(path[-1]) if path else ""
        if isinstance(v, float) and (v != v or v in (float("inf"), float("-inf"))):
            if "json_nan" not in flags:
                flags.append("json_nan")
            detail.append("/".join(map(str, path)) + " non-finite")
        if v is None and ("length" in key or key.endswith("_m")):
            if "json_null_length" not in flags:
                flags.append("json_null_length")
            detail.append("/".join(map(str, path)) + " null")
    return flags, "; ".join(detail[:5])


def lap_count(path):
    """Laps in a records database (a copy is opened), or None."""
    tmp = path + ".count"
    try:
        if not os.path.isfile(path) or os.path.islink(path):
            return None
        shutil.copyfile(path, tmp)
        if os.path.isfile(path + "-wal"):
            shutil.copyfile(path + "-wal", tmp + "-wal")
        c = sqlite3.connect(tmp)
        try:
            return c.execute("SELECT count(*) FROM laps").fetchone()[0]
        finally:
            c.close()
    except (sqlite3.Error, OSError):
        return None
    finally:
        for p in (tmp, tmp + "-wal", tmp + "-shm"):
            if os.path.lexists(p):
                os.unlink(p)


CFG = {}


def init_worker(cfg):
    CFG.update(cfg)
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def limits():
    os.setsid()
    if CFG["mem_mb"] > 0:
        resource.setrlimit(resource.RLIMIT_AS, (CFG["mem_mb"] << 20, CFG["mem_mb"] << 20))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    try:
        os.close(0)  # stdin closed, not merely empty
    except OSError:
        pass


def make_world_accessible(root):
    for dirpath, dirnames, filenames in os.walk(root):
        os.chmod(dirpath, 0o777)
        for f in filenames:
            p = os.path.join(dirpath, f)
            if not os.path.islink(p) and stat.S_ISREG(os.lstat(p).st_mode) and os.lstat(p).st_mode & 0o777:
                os.chmod(p, 0o666)


def do_run(task):
    kind, index = task
    baseline = index < 0
    out, seeds, binary, timeout = CFG["out"], CFG["seeds"], CFG["binary"], CFG["timeout"]
    rng = random.Random("%d:%s:%d" % (CFG["seed"], kind, index))
    run_id = "%s-%04d" % (kind, index) if not baseline else "%s-baseline" % kind
    scratch = os.path.join(out, "scratch", run_id)
    if os.path.exists(scratch):
        shutil.rmtree(scratch)
    home = os.path.join(scratch, "home")
    os.makedirs(home)
    env = base_env(home)
    for d in ("XDG_DATA_HOME", "XDG_CONFIG_HOME", "XDG_RUNTIME_DIR"):
        os.makedirs(env[d], exist_ok=True)
    os.chmod(env["XDG_RUNTIME_DIR"], 0o700)
    try:
        target, args, uses_json, log, special = plan_run(kind, rng, seeds, scratch, baseline)
    except Exception as e:  # a mutation that could not be made is the runner's bug, reported as such
        return {"run": run_id, "kind": kind, "result": "runner_error", "error": repr(e), "flags": ["runner_error"]}
    before = sha256_path(target)
    laps_before = lap_count(target) if kind in DB_KINDS else None
    as_nobody = special == "unreadable" and os.geteuid() == 0
    prefix = ["timeout", "-s", "KILL", str(timeout)]
    if as_nobody:
        make_world_accessible(scratch)
        os.chmod(os.path.join(out, "scratch"), 0o777)
        os.chmod(target, 0)
        prefix += ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"]
    cmd = prefix + [binary] + args
    stdout_path, stderr_path = os.path.join(scratch, ".stdout"), os.path.join(scratch, ".stderr")
    t0 = time.monotonic()
    with open(stdout_path, "wb") as so, open(stderr_path, "wb") as se:
        p = subprocess.Popen(cmd, cwd=scratch, env=env, stdin=None, stdout=so, stderr=se, preexec_fn=limits)
        p.wait()
    elapsed = time.monotonic() - t0
    rc = p.returncode
    stdout = read(stdout_path)[:64 << 20]
    stderr = read(stderr_path)[:1 << 20]
    after = sha256_path(target)

    flags = []
    sig = -rc if rc < 0 else (rc - 128 if rc > 128 else None)
    timed_out = elapsed >= timeout - 0.5 and rc in (124, 137, -9)
    err_text = stderr.decode("utf-8", "replace")
    if timed_out:
        result = "hang"
    elif (sig is not None) or rc in (134, 139) or "AddressSanitizer" in err_text or "runtime error:" in err_text \
            or "LeakSanitizer" in err_text or "terminate called" in err_text:
        result = "crash"
    elif rc in (0, 1, 2):
        result = "exit%d" % rc
    else:
        result = "exit_other"
        flags.append("exit_%d" % rc)
    detail = []
    if result == "exit2":
        if stderr.count(b"\n") > 1 or (stderr.count(b"\n") == 1 and not stderr.endswith(b"\n")):
            flags.append("multi_line_error")
        elif stderr.strip() == b"":
            flags.append("exit2_no_message")
    if result in ("exit0", "exit1", "exit2"):
        # Every message a line of its own starting "redline: ", with no terminal control bytes.
        stray = [l for l in stderr.split(b"\n")[:-1] if not l.startswith(b"redline: ")] if result != "exit2" else []
        if stray:
            flags.append("stray_stderr_line")
            detail.append("stderr line not starting 'redline: ': %s" % short(stray[0], 120))
        if re.search(rb"[\x00-\x08\x0b-\x1f\x7f]", stderr):
            flags.append("control_bytes_in_stderr")
            detail.append("stderr holds control bytes: %r" % re.findall(rb".{0,20}[\x00-\x08\x0b-\x1f\x7f].{0,20}", stderr)[0])
    if result == "exit0" and uses_json:
        jf, jd = check_json(stdout.decode("utf-8", "replace"))
        flags += jf
        if jd:
            detail.append(jd)
    if kind in DB_KINDS and result == "exit2" and before != after:
        flags.append("data_loss")
        detail.append("input changed on exit 2: %s -> %s" % (before[:16], after[:16]))
    if kind in DB_KINDS and result == "exit0" and laps_before is not None:
        laps_after = lap_count(target)
        if laps_after is not None and laps_after < laps_before:
            flags.append("laps_lost")
            detail.append("laps %d -> %d on exit 0" % (laps_before, laps_after))
    if b"bad_alloc" in stderr or b"out of memory" in stderr.lower():
        flags.append("out_of_memory")  # hit the --mem-limit-mb address-space limit
        detail.append("ran out of memory under the %d MiB limit" % CFG["mem_mb"])
    if result in ("crash", "hang"):
        flags.append(result)
    rec = {"run": run_id, "kind": kind, "index": index, "cmd": ["redline"] + args, "as_nobody": as_nobody,
           "mutations": log, "special": special, "rc": rc, "result": result, "flags": flags,
           "elapsed_s": round(elapsed, 3), "stderr": short(stderr, 2000), "stdout_head": short(stdout, 300)}
    if kind in DB_KINDS:
        rec["input_changed"] = before != after
    if elapsed > timeout / 4 and result != "hang":
        rec["slow"] = True  # not a flag: noted in the summary
    if detail:
        rec["detail"] = "; ".join(detail)
    if flags:
        keep = os.path.join(out, "failures", run_id)
        if os.path.exists(keep):
            shutil.rmtree(keep)
        os.makedirs(keep)
        remake = save_inputs(scratch, keep)
        with open(os.path.join(keep, "run.json"), "w") as f:
            json.dump(rec, f, indent=1)
        write(os.path.join(keep, "stdout"), stdout)
        write(os.path.join(keep, "stderr"), stderr)
        with open(os.path.join(keep, "repro.sh"), "w") as f:
            f.write("#!/bin/sh\n# %s: %s\n" % (run_id, "; ".join(log)[:3000].replace("\n", "\\n")))
            f.write("# Makes the run's scratch folder again from inputs/ and runs its command.\n")
            f.write("S=%s\nrm -rf \"$S\" && mkdir -p \"$S\" && cp -a \"$(dirname \"$0\")/inputs/.\" \"$S/\" && cd \"$S\" || exit 9\n"
                    % shlex_quote(scratch))
            if as_nobody:
                f.write("chmod -R a+rwX \"$S\"\n")
            f.writelines(line + "\n" for line in remake)
            f.write("env -i %s %s <&-\necho \"exit $?\"\n" % (" ".join("%s=%s" % (k, shlex_quote(v)) for k, v in env.items()),
                                                  " ".join(shlex_quote(c) for c in cmd)))
        os.chmod(os.path.join(keep, "repro.sh"), 0o755)
        rec["kept"] = keep
    shutil.rmtree(scratch, ignore_errors=True)
    return rec


def shlex_quote(s):
    import shlex
    return shlex.quote(s)


def save_inputs(scratch, keep):
    """Copies the run's regular files into keep/inputs; returns the shell lines (relative to the
    scratch folder) that make again what cannot be copied: FIFOs, symlinks, empty folders,
    unreadable and sparse files."""
    remake = []
    for dirpath, dirnames, filenames in os.walk(scratch):
        rel = os.path.relpath(dirpath, scratch)
        for name in filenames + [d for d in dirnames if os.path.islink(os.path.join(dirpath, d))]:
            p = os.path.join(dirpath, name)
            relp = os.path.normpath(os.path.join(rel, name))
            if relp.startswith("."):
                continue
            st = os.lstat(p)
            dst = os.path.join(keep, "inputs", relp)
            os.makedirs(os.path.dirname(dst), exist_ok=True)
            q = shlex_quote(relp)
            if stat.S_ISLNK(st.st_mode):
                remake.append("ln -s %s %s" % (shlex_quote(os.readlink(p)), q))
            elif stat.S_ISREG(st.st_mode):
                if st.st_size > (64 << 20):
                    with open(p, "rb") as f:
                        write(dst, f.read(1 << 20).rstrip(b"\0"))
                    remake.append("truncate -s %d %s  # sparse" % (st.st_size, q))
                else:
                    shutil.copyfile(p, dst)
                if st.st_mode & 0o777 == 0:
                    remake.append("chmod 000 %s" % q)
            elif stat.S_ISFIFO(st.st_mode):
                remake.append("mkfifo %s" % q)
        for d in dirnames:
            p = os.path.join(dirpath, d)
            if not os.path.islink(p) and not os.listdir(p):
                remake.append("mkdir -p %s" % shlex_quote(os.path.normpath(os.path.join(rel, d))))
    return remake


# ---------------------------------------------------------------------------------------------
# Summary


COLUMNS = ["runs", "exit 0", "exit 1", "exit 2", "crashes", "hangs", "multi-line errors", "other flags"]


def summarize(records, kinds):
    rows = {}
    for k in kinds + ["total"]:
        rows[k] = dict.fromkeys(COLUMNS, 0)
    for r in records:
        for k in (r["kind"], "total"):
            row = rows[k]
            row["runs"] += 1
            res = r["result"]
            if res in ("exit0", "exit1", "exit2"):
                row["exit %s" % res[-1]] += 1
            elif res == "crash":
                row["crashes"] += 1
            elif res == "hang":
                row["hangs"] += 1
            fl = [f for f in r.get("flags", []) if f not in ("crash", "hang")]
            if "multi_line_error" in fl:
                row["multi-line errors"] += 1
            if any(f != "multi_line_error" for f in fl):
                row["other flags"] += 1
    lines = ["| kind | " + " | ".join(COLUMNS) + " |", "|---|" + "---:|" * len(COLUMNS)]
    for k in kinds + ["total"]:
        name = "**total**" if k == "total" else k
        lines.append("| %s | %s |" % (name, " | ".join(str(rows[k][c]) for c in COLUMNS)))
    return "\n".join(lines), rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="Kinds: " + ", ".join(KIND_WEIGHTS) + ".\nRuns are split over the kinds in "
                                        "the proportions %s." % ", ".join("%s %d" % kv for kv in KIND_WEIGHTS.items()))
    ap.add_argument("--binary", default=os.path.join(REPO, "build/src/app/redline"))
    ap.add_argument("--runs", type=int, default=DEFAULT_RUNS, help="total runs over the kinds (default %(default)s)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="/tmp/redline-mutate")
    ap.add_argument("--kinds", default=",".join(KIND_WEIGHTS))
    ap.add_argument("--timeout", type=int, default=60, help="seconds per run (default %(default)s)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--mem-limit-mb", type=int, default=None,
                    help="address-space limit per run, so that a runaway allocation fails instead of starving the "
                         "machine (default 4096; none for a sanitizer build, 0 for none)")
    ap.add_argument("--only", default="", help="run only these runs of the plan (kind-NNNN,...), to reproduce them")
    a = ap.parse_args()
    kinds = [k.strip() for k in a.kinds.split(",") if k.strip()]
    for k in kinds:
        if k not in KIND_WEIGHTS:
            ap.error("unknown kind %r (kinds: %s)" % (k, ", ".join(KIND_WEIGHTS)))
    binary = os.path.abspath(a.binary)
    if not os.access(binary, os.X_OK):
        ap.error("%s is not an executable" % binary)
    if a.mem_limit_mb is None:
        with open(binary, "rb") as f:
            a.mem_limit_mb = 0 if b"__asan_init" in f.read() else 4096
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    os.chmod(out, 0o755)
    for d in ("scratch", "failures"):
        if os.path.isdir(os.path.join(out, d)):
            shutil.rmtree(os.path.join(out, d))
        os.makedirs(os.path.join(out, d))
    started = time.time()
    # A copy of the binary is what runs: a rebuild during the run cannot swap it mid-way.
    given = binary
    os.makedirs(os.path.join(out, "bin"), exist_ok=True)
    binary = os.path.join(out, "bin", "redline")
    shutil.copyfile(given, binary + ".tmp")
    os.chmod(binary + ".tmp", 0o755)
    os.replace(binary + ".tmp", binary)
    with open(binary, "rb") as f:
        binary_sha = hashlib.sha256(f.read()).hexdigest()
    binary_mtime = time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime(os.stat(given).st_mtime))
    print("mutate: %s (%s, sha256 %s) copied to %s" % (given, binary_mtime, binary_sha[:16], binary), file=sys.stderr)
    seeds = make_seeds(binary, out)
    # Runs per kind: --runs split in the kinds' proportions (largest remainder), reproducible.
    total_w = sum(KIND_WEIGHTS[k] for k in kinds)
    quotas = {k: a.runs * KIND_WEIGHTS[k] // total_w for k in kinds}
    rest = a.runs - sum(quotas.values())
    for k in sorted(kinds, key=lambda k: -(a.runs * KIND_WEIGHTS[k] % total_w))[:rest]:
        quotas[k] += 1
    tasks = [(k, i) for k in kinds for i in range(quotas[k])]
    random.Random(a.seed).shuffle(tasks)  # mix slow and fast kinds over the workers
    if a.only:
        wanted = set(a.only.split(","))
        tasks = [t for t in tasks if "%s-%04d" % t in wanted]
    cfg = {"out": out, "seeds": seeds, "binary": binary, "timeout": a.timeout, "seed": a.seed, "mem_mb": a.mem_limit_mb}
    # Each kind's command on its unmutated seed first: mutations of a seed the binary already
    # refuses would test little, so a baseline that does not exit 0 is said loudly.
    with multiprocessing.Pool(a.jobs, init_worker, (cfg,)) as pool:
        baselines = pool.map(do_run, [(k, -1) for k in kinds], chunksize=1)
    for b in baselines:
        ok = b["result"] == "exit0" and not b.get("flags")
        if b["kind"] == "ghost" and '"ghost_loaded":true' not in b.get("stdout_head", ""):
            ok = False  # the seed ghost must be raced, or its mutations test only the refusal
        print("mutate: baseline %-13s %s %s %.1f s%s" % (b["kind"], b["result"], ",".join(b.get("flags", [])),
              b.get("elapsed_s", 0), "" if ok else "  <-- THE SEED ITSELF FAILS: " + b.get("stderr", "")[:300]),
              file=sys.stderr)
    with open(os.path.join(out, "baseline.jsonl"), "w") as f:
        f.writelines(json.dumps(b) + "\n" for b in baselines)
    records = []
    jsonl = os.path.join(out, "runs.jsonl")
    with open(jsonl, "w") as log, multiprocessing.Pool(a.jobs, init_worker, (cfg,)) as pool:
        for n, rec in enumerate(pool.imap_unordered(do_run, tasks, chunksize=1), 1):
            records.append(rec)
            log.write(json.dumps(rec) + "\n")
            log.flush()
            if rec.get("flags"):
                print("mutate: %s %s %s: %s" % (rec["run"], rec["result"], ",".join(rec["flags"]),
                                                "; ".join(rec.get("mutations", []))[:300]), file=sys.stderr)
            if n % 100 == 0 or n == len(tasks):
                print("mutate: %d/%d runs, %.0f s" % (n, len(tasks), time.time() - started), file=sys.stderr)
    records.sort(key=lambda r: (kinds.index(r["kind"]), r.get("index", 0)))
    with open(jsonl, "w") as log:
        log.writelines(json.dumps(r) + "\n" for r in records)
    table, rows = summarize(records, kinds)
    wall = time.time() - started
    header = ("Mutation runs: `scripts/mutate --seed %d --runs %d --kinds %s` against %s (built %s, sha256 %s), "
              "timeout %d s, %d workers, %.0f s wall (%s to %s UTC).\n\n" % (
                  a.seed, a.runs, ",".join(kinds), given, binary_mtime, binary_sha[:16], a.timeout, a.jobs, wall,
                  time.strftime("%H:%M:%S", time.gmtime(started)), time.strftime("%H:%M:%S", time.gmtime())))
    flagged = [r for r in records if r.get("flags")]
    lines = [header + table, ""]
    counts = {}
    for r in flagged:
        for f in r["flags"]:
            counts[f] = counts.get(f, 0) + 1
    if counts:
        lines.append("Flags: " + ", ".join("%s %d" % kv for kv in sorted(counts.items())) + ".\n")
    bad_base = [b for b in baselines if b["result"] != "exit0" or b.get("flags")]
    lines.append("Baselines (each kind's command on its unmutated seed): %s.\n" %
                 ("all exit 0" if not bad_base else "FAILING: " + ", ".join(b["kind"] for b in bad_base)))
    if flagged:
        lines.append("Flagged runs (inputs and a repro.sh under %s/failures/):\n" % out)
        for r in flagged:
            lines.append("- %s: %s %s (rc %s, %.1f s): %s; `%s`; %sstderr: %s" % (
                r["run"], r["result"], ",".join(r["flags"]), r.get("rc"), r.get("elapsed_s", 0),
                "; ".join(r.get("mutations", []))[:300].replace("\n", "\\n"), " ".join(r.get("cmd", [])),
                ("detail: %s; " % r["detail"]) if r.get("detail") else "",
                short(r.get("stderr", "").strip().replace("\n", " | "), 300)))
        lines.append("")
    slow = [r for r in records if r.get("slow")]
    if slow:
        lines.append("Slow runs (over a quarter of the timeout, not hangs): " + ", ".join(
            "%s %.1f s (%s)" % (r["run"], r["elapsed_s"], "; ".join(r.get("mutations", []))[:100]) for r in slow) + "\n")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(text)
    print(text)
    shutil.rmtree(os.path.join(out, "scratch"), ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
