#!/usr/bin/env python3
"""Checks the packed Unity package (scripts/pack-unity.sh) as Unity's importer would read it: every
file and folder has a .meta with a unique GUID; each native plugin's .meta enables the Editor and
exactly one Standalone player, with the CPU of the machine code actually in the binary (read from its
ELF or PE header); and each plugin's file name is the one C#'s DllImport("kinematic_joints") probes
for on its platform. Usage: check_package.py PACKAGE_DIR
"""
import pathlib
import re
import struct
import sys

package = pathlib.Path(sys.argv[1])
problems = []


def machine_of(binary: pathlib.Path) -> str:
    data = binary.read_bytes()[:4096]
    if data[:4] == b"\x7fELF":
        return {0x3E: "x86_64", 0xB7: "ARM64"}.get(struct.unpack_from("<H", data, 18)[0], "unknown")
    if data[:2] == b"MZ":
        pe = struct.unpack_from("<I", data, 0x3C)[0]
        return {0x8664: "x86_64", 0xAA64: "ARM64"}.get(struct.unpack_from("<H", data, pe + 4)[0], "unknown")
    return "not a native library"


def entries(meta: str):
    """(platform, enabled, settings) of each platformData entry."""
    for block in meta.split("  - first:\n")[1:]:
        platform = block.splitlines()[0].strip()
        enabled = re.search(r"enabled: (\d)", block).group(1) == "1"
        settings = dict(re.findall(r"^        ([A-Za-z ]+): (\S+)$", block, re.M))
        yield platform, enabled, settings


library = re.search(r'const string Library = "([^"]+)"', (package / "Runtime/Binding/Native.cs").read_text()).group(1)
expected_names = {"Windows": f"{library}.dll", "Linux": f"lib{library}.so"}
guids = {}
plugins = 0
for path in sorted(package.rglob("*")):
    parts = path.relative_to(package).parts
    if path.suffix == ".meta" or any(p.startswith(".") or p.endswith("~") for p in parts):
        continue
    meta_path = pathlib.Path(str(path) + ".meta")
    if not meta_path.exists():
        problems.append(f"{path}: no .meta")
        continue
    meta = meta_path.read_text()
    guid = re.search(r"^guid: ([0-9a-f]{32})$", meta, re.M)
    if not guid:
        problems.append(f"{meta_path}: no 32-digit guid")
    elif guid.group(1) in guids:
        problems.append(f"{meta_path}: guid also used by {guids[guid.group(1)]}")
    else:
        guids[guid.group(1)] = meta_path
    if "PluginImporter" not in meta:
        continue
    plugins += 1
    machine = machine_of(path)
    data = list(entries(meta))
    editor = [s for p, e, s in data if p == "Editor: Editor" and e]
    players = [(p, s) for p, e, s in data if p.startswith("Standalone:") and e]
    os_name = parts[1] if len(parts) > 2 else "?"
    if len(editor) != 1 or editor[0].get("CPU") != machine or editor[0].get("OS") != os_name:
        problems.append(f"{meta_path}: the Editor entry should be OS {os_name}, CPU {machine}: {editor}")
    if len(players) != 1 or players[0][1].get("CPU") != machine:
        problems.append(f"{meta_path}: one Standalone player with CPU {machine} expected: {players}")
    if path.name != expected_names.get(os_name):
        problems.append(f"{path}: DllImport(\"{library}\") looks for {expected_names.get(os_name)} on {os_name}")
if plugins != 3:
    problems.append(f"{plugins} native plugins, 3 expected")
print("\n".join(problems) if problems else f"ok: {len(guids)} .meta files, {plugins} plugins with their platform and CPU")
sys.exit(1 if problems else 0)
