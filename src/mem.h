/* mem.h -- the memory a run may use: the ceiling model_check holds a
 * scene's estimate to (doc/interface.md, RECIP_MEM_MAX).
 *
 * RECIP_MEM_MAX when it is set (bytes; a suffix K, M, G or T for powers
 * of 1024); else the smallest of what the machine says: the memory
 * available now (MemAvailable, /proc/meminfo), the cgroup's limit
 * (memory.max, cgroup v2, or memory.limit_in_bytes, v1, of the process's
 * cgroup and of the cgroup root it sees), and SLURM's allocation
 * (SLURM_MEM_PER_NODE, or SLURM_MEM_PER_CPU times SLURM_CPUS_PER_TASK,
 * megabytes); MEM_FALLBACK when none of them says.
 */
#ifndef RECIP_MEM_H
#define RECIP_MEM_H

#include <stddef.h>

#define MEM_FALLBACK (16.0 * 1073741824.0)

/* The ceiling in bytes; what set it into from (n chars): "RECIP_MEM_MAX",
 * "MemAvailable", "cgroup memory.max", "SLURM_MEM_PER_NODE", ...  *fixed
 * is 0 when it may change from one moment to the next (MemAvailable).  A
 * malformed RECIP_MEM_MAX is warned of on stderr (once) and ignored. */
double mem_ceiling(char *from, size_t n, int *fixed);

/* A size "12", "4G", "500M" (K, M, G, T: powers of 1024; a B after them
 * allowed), at least 0, into *v.  1, or 0 if s is not one. */
int mem_parse_size(const char *s, double *v);

/* bytes as "34.4 MiB", "24.1 GiB" into buf (n chars). */
void mem_size(double bytes, char *buf, size_t n);

#endif
