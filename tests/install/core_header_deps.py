#!/usr/bin/env python3
"""Every header (and .ipp) of the htamp::core component (cmake/sources.cmake's list, read from the installed
tree's htamp-core-targets.cmake) compiled on its own with -M: the files it includes must all be
htamp::core headers, Eigen's or the standard library's (the compiler's and libc's). Prints one line
per header that reaches further, naming the file it reached, and exits 1 if any does."""
import pathlib, re, subprocess, sys

cxx, prefix = sys.argv[1], pathlib.Path(sys.argv[2])
targets = (prefix / "share/cmake/htamp/htamp-core-targets.cmake").read_text()
# The headers and the .ipp files of their HTAMP_DECL definitions (the header includes its .ipp).
headers = sorted(set(re.findall(r'\$\{_IMPORT_PREFIX\}/(include/htamp/[^";]+\.(?:hpp|ipp))', targets)))
if not headers:
    sys.exit("core_header_deps: no headers listed in htamp-core-targets.cmake")
core = {str(prefix / h) for h in headers}
eigen = "/usr/include/eigen3"
# The standard library: libstdc++'s headers and libc's (the compiler's implicit system folders).
std_dirs = ("/usr/include/c++/", "/usr/lib/gcc/", "/usr/include/x86_64-linux-gnu/", "/usr/include/linux/",
            "/usr/include/asm-generic/")
libc_top = re.compile(r"^/usr/include/[a-z_0-9-]+\.h$")
bad = []
for h in headers:
    out = subprocess.run([cxx, "-std=c++20", "-M", "-x", "c++", "-I", str(prefix / "include"), "-isystem", eigen,
                          str(prefix / h)], capture_output=True, text=True)
    if out.returncode != 0:
        bad.append(f"{h}: does not preprocess on its own:\n{out.stderr}")
        continue
    deps = out.stdout.replace("\\\n", " ").split(":", 1)[1].split()
    for d in deps:
        p = str(pathlib.Path(d).resolve()) if not d.startswith("/usr/include/") else d
        if d in core or p in core or d.startswith(eigen + "/") or d.startswith(std_dirs) or libc_top.match(d):
            continue
        bad.append(f"{h}: includes {d}")
        break
if bad:
    print("core headers reaching beyond Eigen and the standard library:\n  " + "\n  ".join(bad))
    sys.exit(1)
print(f"core_header_deps: {len(headers)} htamp::core headers include only htamp::core, Eigen and the standard library")
