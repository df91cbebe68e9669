"""The tags of a wheel against the library it carries.

check_wheel.py --platform-tag LIBRARY   prints the platform tag LIBRARY calls for
check_wheel.py WHEEL...                 checks each wheel: py3-none (the binding is ctypes), one native
                                        library for the platform its tag names, needing nothing but the
                                        C runtime, and for Linux a manylinux glibc no older than the
                                        newest glibc symbol version the library asks for.
"""
import os
import re
import subprocess
import sys
import tempfile
import zipfile

# What a manylinux wheel may need from the system (PEP 600's libraries of the C runtime).
LINUX_RUNTIME = re.compile(r"^(libc\.so\.6|libm\.so\.6|libpthread\.so\.0|libdl\.so\.2|librt\.so\.1|libgcc_s\.so\.1|ld-linux-[a-z0-9-]+\.so\.\d+)$")
WINDOWS_SYSTEM = re.compile(r"^(kernel32|msvcrt|user32|advapi32|ws2_32|ntdll|bcrypt)\.dll$", re.IGNORECASE)
ELF_MACHINES = {"Advanced Micro Devices X86-64": "x86_64", "AArch64": "aarch64"}
NATIVE = re.compile(r"\.(so(\.\d+)*|dll|dylib)$")


def run(*command):
    return subprocess.run(command, check=True, capture_output=True, text=True).stdout


def fail(message):
    print(f"check_wheel: {message}", file=sys.stderr)
    sys.exit(1)


def is_pe(path):
    with open(path, "rb") as f:
        return f.read(2) == b"MZ"


def platform_tag(library):
    """The narrowest platform tag the library fits, after checking what it needs."""
    if is_pe(library):
        header = run("x86_64-w64-mingw32-objdump", "-f", library)
        if "x86-64" not in header:
            fail(f"{library} is not an x64 DLL: {header.strip()}")
        needed = re.findall(r"DLL Name: (\S+)", run("x86_64-w64-mingw32-objdump", "-p", library))
        extra = [name for name in needed if not WINDOWS_SYSTEM.match(name)]
        if extra:
            fail(f"{library} needs DLLs a Windows machine lacks: {extra}")
        return "win_amd64"
    machine = re.search(r"Machine:\s+(.*)", run("readelf", "-h", library)).group(1).strip()
    if machine not in ELF_MACHINES:
        fail(f"{library}: no wheel platform for the machine {machine}")
    needed = re.findall(r"\(NEEDED\).*\[(.*)\]", run("readelf", "-d", library))
    extra = [name for name in needed if not LINUX_RUNTIME.match(name)]
    if extra:
        fail(f"{library} needs libraries outside the C runtime: {extra}")
    symbols = run("readelf", "--dyn-syms", "-W", library)
    cxx = sorted(set(re.findall(r"@(GLIBCXX_[\d.]+|CXXABI_[\d.]+)", symbols)))
    if cxx:
        fail(f"{library} asks the system for its C++ library: {cxx}")
    versions = [tuple(map(int, v)) for v in re.findall(r"@GLIBC_(\d+)\.(\d+)", symbols)]
    if not versions:
        fail(f"{library} asks for no glibc symbol version: not a glibc library")
    major, minor = max(versions)
    return f"manylinux_{major}_{minor}_{ELF_MACHINES[machine]}"


def tag_fits(claimed, needed):
    if claimed == needed:
        return True
    a = re.match(r"manylinux_(\d+)_(\d+)_(\w+)$", claimed)
    b = re.match(r"manylinux_(\d+)_(\d+)_(\w+)$", needed)
    # A newer glibc in the tag than the library needs narrows the wheel, but is not wrong.
    return bool(a and b and a.group(3) == b.group(3) and (int(a.group(1)), int(a.group(2))) >= (int(b.group(1)), int(b.group(2))))


def check_wheel(path):
    name = os.path.basename(path)
    match = re.match(r"^kinematic_joints-([^-]+)-([^-]+)-([^-]+)-([^-]+)\.whl$", name)
    if not match:
        fail(f"{name} is not a wheel file name")
    version, python, abi, platform = match.groups()
    if (python, abi) != ("py3", "none"):
        fail(f"{name}: a ctypes binding fits any Python 3: the tag should be py3-none, not {python}-{abi}")
    with zipfile.ZipFile(path) as wheel:
        names = wheel.namelist()
        metadata = wheel.read(f"kinematic_joints-{version}.dist-info/WHEEL").decode()
        if f"Tag: {python}-{abi}-{platform}" not in metadata or "Root-Is-Purelib: false" not in metadata:
            fail(f"{name}: its WHEEL metadata does not say its own tag: {metadata}")
        native = [n for n in names if NATIVE.search(n)]
        if len(native) != 1:
            fail(f"{name} carries {len(native)} native libraries, not one: {native}")
        if "kinematic_joints/THIRD_PARTY_NOTICES.md" not in names:
            fail(f"{name} lacks the notices of what its library carries")
        with tempfile.TemporaryDirectory() as work:
            library = wheel.extract(native[0], work)
            needed = platform_tag(library)
    if not tag_fits(platform, needed):
        fail(f"{name}: tagged {platform}, but its library {native[0]} needs {needed}")
    print(f"ok: {name}: {native[0]} needs {needed}")


def main(arguments):
    if len(arguments) == 2 and arguments[0] == "--platform-tag":
        print(platform_tag(arguments[1]))
        return
    if not arguments:
        fail(__doc__)
    for path in arguments:
        check_wheel(path)


if __name__ == "__main__":
    main(sys.argv[1:])
