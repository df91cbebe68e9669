#!/usr/bin/env python3
"""Writes the .meta file Unity's importer expects beside every file and folder of the UPM package
(a package from a git URL or a tarball is read-only to Unity, so it cannot write them itself).

The native plugins' metas set each plugin's platform and CPU: the two Linux libraries share a file
name and are told apart by CPU alone. GUIDs are derived from the package path, so that they stay the
same from one packing to the next. Usage: unity_meta.py PACKAGE_DIR
"""
import hashlib
import pathlib
import sys

# Plugin folder -> (Editor OS, CPU, the Standalone player it serves).
PLUGINS = {
    "Plugins/Windows/x86_64": ("Windows", "x86_64", "Win64"),
    "Plugins/Linux/x86_64": ("Linux", "x86_64", "Linux64"),
    "Plugins/Linux/arm64": ("Linux", "ARM64", "Linux64"),
}
PLAYERS = ["Linux64", "OSXUniversal", "Win", "Win64"]


def guid(relative: str) -> str:
    return hashlib.md5(("kinematic-joints/" + relative).encode()).hexdigest()


def platform_entry(first: str, enabled: bool, settings: dict) -> str:
    lines = [f"  - first:\n      {first}\n    second:\n      enabled: {int(enabled)}\n      settings:"]
    if not settings:
        lines[0] += " {}"
    for key, value in settings.items():
        lines.append(f"        {key}: {value}")
    return "\n".join(lines)


def plugin_importer(os_name: str, cpu: str, player: str) -> str:
    excludes = {"Exclude Editor": 0}
    excludes.update({f"Exclude {p}": int(p != player) for p in PLAYERS})
    entries = [
        platform_entry(": Any", False, excludes),
        platform_entry("Any: ", False, {}),
        platform_entry("Editor: Editor", True, {"CPU": cpu, "DefaultValueInitialized": "true", "OS": os_name}),
    ]
    entries += [platform_entry(f"Standalone: {p}", p == player, {"CPU": cpu if p == player else "None"}) for p in PLAYERS]
    return (
        "PluginImporter:\n  externalObjects: {}\n  serializedVersion: 2\n  iconMap: {}\n  executionOrder: {}\n"
        "  defineConstraints: []\n  isPreloaded: 0\n  isOverridable: 0\n  isExplicitlyReferenced: 0\n"
        "  validateReferences: 1\n  platformData:\n" + "\n".join(entries) + "\n"
        "  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
    )


def importer(path: pathlib.Path, relative: str) -> str:
    if path.is_dir():
        return "folderAsset: yes\nDefaultImporter:\n  externalObjects: {}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
    folder = str(pathlib.PurePosixPath(relative).parent)
    if folder in PLUGINS:
        return plugin_importer(*PLUGINS[folder])
    if path.suffix == ".cs":
        return ("MonoImporter:\n  externalObjects: {}\n  serializedVersion: 2\n  defaultReferences: []\n  executionOrder: 0\n"
                "  icon: {instanceID: 0}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n")
    if path.suffix == ".asmdef":
        return "AssemblyDefinitionImporter:\n  externalObjects: {}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
    return "TextScriptImporter:\n  externalObjects: {}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"


def main() -> int:
    package = pathlib.Path(sys.argv[1])
    written = 0
    for path in sorted(package.rglob("*")):
        relative = path.relative_to(package).as_posix()
        # Unity skips hidden entries and those ending in '~' (Tests~), and their contents.
        if path.suffix == ".meta" or any(part.startswith(".") or part.endswith("~") for part in pathlib.PurePosixPath(relative).parts):
            continue
        pathlib.Path(str(path) + ".meta").write_text(f"fileFormatVersion: 2\nguid: {guid(relative)}\n" + importer(path, relative))
        written += 1
    print(f"{written} .meta files")
    return 0


if __name__ == "__main__":
    sys.exit(main())
