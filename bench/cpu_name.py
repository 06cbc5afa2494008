"""The CPU a figure was measured on, as the Python benchmarks print it:
lscpu's model name with its family and model (a VM often says only "AMD EPYC")
and the widest SIMD it runs, e.g. "AMD EPYC family 26 model 2, 2 CPUs, AVX-512"."""
import subprocess


def cpu_name():
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return "unknown CPU"
    fields = dict(line.split(":", 1) for line in out.splitlines() if ":" in line)
    field = lambda name: fields.get(name, "").strip()   # noqa: E731
    flags = field("Flags").split()
    simd = "AVX-512" if "avx512f" in flags else "AVX2" if "avx2" in flags else "SSE4" if "sse4_2" in flags else "scalar"
    return f"{field('Model name')} family {field('CPU family')} model {field('Model')}, {field('CPU(s)')} CPUs, {simd}"
