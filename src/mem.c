/* mem.c -- the memory a run may use (see mem.h). */
#include "mem.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int mem_parse_size(const char *s, double *v)
{
    char *end;
    double x = strtod(s, &end);
    switch (toupper((unsigned char)*end)) {
    case 'K': x *= 1024.0; end++; break;
    case 'M': x *= 1048576.0; end++; break;
    case 'G': x *= 1073741824.0; end++; break;
    case 'T': x *= 1099511627776.0; end++; break;
    default: break;
    }
    if (toupper((unsigned char)*end) == 'B') end++;
    if (end == s || *end || !(x >= 0)) return 0;
    *v = x;
    return 1;
}

/* The number in the first line of path, or 0 (none, "max", unlimited). */
static double mem_file(const char *path)
{
    FILE *f = fopen(path, "r");
    char line[64];
    double v = 0;
    if (!f) return 0;
    if (fgets(line, sizeof line, f) && isdigit((unsigned char)line[0])) v = strtod(line, NULL);
    fclose(f);
    return v > 0 && v < 1e18 ? v : 0;      /* v1 writes "no limit" as about 2^63 */
}

/* /proc/meminfo's MemAvailable in bytes, or 0. */
static double mem_available(void)
{
    FILE *f = fopen("/proc/meminfo", "r");
    char line[128];
    double kb = 0;
    if (!f) return 0;
    while (fgets(line, sizeof line, f))
        if (sscanf(line, "MemAvailable: %lf kB", &kb) == 1) break;
    fclose(f);
    return kb * 1024.0;
}

/* The smallest cgroup limit of this process, or 0: memory.max (v2) or
 * memory.limit_in_bytes (v1), of its cgroup (/proc/self/cgroup) and of the
 * root of the hierarchy it sees (a container's own). */
static double mem_cgroup(void)
{
    FILE *f = fopen("/proc/self/cgroup", "r");
    char line[1024], path[1200];
    double lim = 0, v;
    int k;
    static const char *const root[] = { "/sys/fs/cgroup/memory.max",
                                        "/sys/fs/cgroup/memory/memory.limit_in_bytes" };
    for (k = 0; k < 2; k++)
        if ((v = mem_file(root[k])) > 0 && (lim == 0 || v < lim)) lim = v;
    if (!f) return lim;
    while (fgets(line, sizeof line, f)) {
        char *p = strchr(line, ':'), *q = p ? strchr(p + 1, ':') : NULL;
        if (!q) continue;
        q[strcspn(q, "\n")] = '\0';
        if (!strncmp(p, "::", 2))
            snprintf(path, sizeof path, "/sys/fs/cgroup%s/memory.max", q + 1);
        else if (strstr(p, "memory"))
            snprintf(path, sizeof path, "/sys/fs/cgroup/memory%s/memory.limit_in_bytes", q + 1);
        else continue;
        if ((v = mem_file(path)) > 0 && (lim == 0 || v < lim)) lim = v;
    }
    fclose(f);
    return lim;
}

/* SLURM's allocation for this task in bytes (and which variable), or 0. */
static double mem_slurm(const char **which)
{
    const char *node = getenv("SLURM_MEM_PER_NODE"), *cpu = getenv("SLURM_MEM_PER_CPU");
    const char *ncpu = getenv("SLURM_CPUS_PER_TASK");
    double mb, n = ncpu && atoi(ncpu) > 0 ? atoi(ncpu) : 1;
    if (node && (mb = strtod(node, NULL)) > 0) {
        *which = "SLURM_MEM_PER_NODE";
        return mb * 1048576.0;
    }
    if (cpu && (mb = strtod(cpu, NULL)) > 0) {
        *which = "SLURM_MEM_PER_CPU";
        return mb * n * 1048576.0;
    }
    return 0;
}

double mem_ceiling(char *from, size_t n, int *fixed)
{
    static int warned = 0;
    const char *e = getenv("RECIP_MEM_MAX"), *which = "";
    double v, best = 0, s;
    *fixed = 1;
    if (e && *e) {
        if (mem_parse_size(e, &v) && v > 0) {
            snprintf(from, n, "RECIP_MEM_MAX");
            return v;
        }
        if (!warned)
            fprintf(stderr, "recip: warning: RECIP_MEM_MAX='%s' ignored: expected a size in "
                    "bytes, with K, M, G or T for powers of 1024 (24G, 500M)\n", e);
        warned = 1;
    }
    snprintf(from, n, "no limit known: recip's default");
    if ((v = mem_available()) > 0) {
        best = v;
        *fixed = 0;
        snprintf(from, n, "MemAvailable");
    }
    if ((v = mem_cgroup()) > 0 && (best == 0 || v < best)) {
        best = v;
        *fixed = 1;
        snprintf(from, n, "the cgroup's memory limit");
    }
    if ((s = mem_slurm(&which)) > 0 && (best == 0 || s < best)) {
        best = s;
        *fixed = 1;
        snprintf(from, n, "%s", which);
    }
    return best > 0 ? best : MEM_FALLBACK;
}

void mem_size(double bytes, char *buf, size_t n)
{
    static const char *const unit[] = { "B", "KiB", "MiB", "GiB", "TiB", "PiB" };
    int u = 0;
    while (bytes >= 1024 && u < 5) {
        bytes /= 1024;
        u++;
    }
    snprintf(buf, n, u ? "%.4g %s" : "%.0f %s", bytes, unit[u]);
}
