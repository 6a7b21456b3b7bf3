/* folder.c -- a run's output folder: its lock and the files a run owns
 * there (see folder.h). */
#include "folder.h"

#include "out.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ------------------------------------------------------------------ */
/* The lock */

/* The holder's "pid host" from the lock file fd, and the pid the system
 * names (fcntl F_GETLK; 0 over a file system that cannot say). */
static void folder_holder(int fd, long *pid, char *host, size_t n)
{
    struct flock fl;
    char buf[512];
    ssize_t k;
    long p = 0;
    *pid = 0;
    host[0] = '\0';
    memset(&fl, 0, sizeof fl);
    fl.l_type = F_WRLCK;
    fl.l_whence = SEEK_SET;
    if (!fcntl(fd, F_GETLK, &fl) && fl.l_type != F_UNLCK) *pid = (long)fl.l_pid;
    if ((k = pread(fd, buf, sizeof buf - 1, 0)) > 0) {
        char h[256] = "";
        buf[k] = '\0';
        if (sscanf(buf, "%ld %255s", &p, h) >= 1 && p > 0) {
            *pid = p;            /* its own word: right across hosts too */
            snprintf(host, n, "%s", h);
        }
    }
}

int folder_lock(folder_lock_t *l, const char *dir, long *pid, char *host, size_t n)
{
    int tries, a = snprintf(l->path, sizeof l->path, "%s/.lock", dir);
    char me[300], name[256];
    l->fd = -1;
    *pid = 0;
    host[0] = '\0';
    if (a < 0 || (size_t)a >= sizeof l->path) return out_failed(dir, ENAMETOOLONG);
    if (gethostname(name, sizeof name)) strcpy(name, "unknown");
    name[sizeof name - 1] = '\0';
    snprintf(me, sizeof me, "%ld %s\n", (long)getpid(), name);
    /* the holder removes the file as it lets go: a file opened just
     * before that, and locked just after, is no longer the lock */
    for (tries = 0; tries < 100; tries++) {
        struct flock fl;
        struct stat sa, sb;
        int fd = open(l->path, O_RDWR | O_CREAT, 0666);
        if (fd < 0) return out_failed(l->path, errno);
        memset(&fl, 0, sizeof fl);
        fl.l_type = F_WRLCK;
        fl.l_whence = SEEK_SET;
        if (fcntl(fd, F_SETLK, &fl)) {
            int e = errno;
            if (e == EACCES || e == EAGAIN) {
                folder_holder(fd, pid, host, n);
                close(fd);
                return 1;
            }
            close(fd);
            out_failed(l->path, e);
            /* a file system without locks (NFS without its lock service) */
            return e == ENOLCK || e == EOPNOTSUPP || e == ENOSYS ? 2 : -1;
        }
        if (!fstat(fd, &sa) && !stat(l->path, &sb) && sa.st_ino == sb.st_ino &&
            sa.st_dev == sb.st_dev) {
            size_t len = strlen(me);
            if (ftruncate(fd, 0) || pwrite(fd, me, len, 0) != (ssize_t)len) {
                int e = errno ? errno : EIO;
                close(fd);
                return out_failed(l->path, e);
            }
            l->fd = fd;
            return 0;
        }
        close(fd);
    }
    return out_failed(l->path, EAGAIN);
}

void folder_unlock(folder_lock_t *l)
{
    if (l->fd < 0) return;
    unlink(l->path);                  /* before the lock goes: see folder_lock */
    close(l->fd);
    l->fd = -1;
}

/* ------------------------------------------------------------------ */
/* The outputs */

/* Every name a run may write (but the field files and check-mesh/):
 * what an older recip's run.info, which lists none, stands for. */
static const char *const folder_names[] = {
    "deck.echo", "run.info", "summary.dat", "profile.dat", "approach.dat",
    "history.dat", "cycles.dat", "snapshots.dat", "fields.pvd", "checkpoint",
    "checkpoint.end", "status", "sweep.dat", "sweep-W_vs_V.dat", "sweep-W_vs_MU.dat"
};
#define NNAME ((int)(sizeof folder_names / sizeof folder_names[0]))
#define FOLDER_COMPANION "check-mesh/"

/* Append name and a blank to buf (n chars, len used); a name that does
 * not fit is left out. */
static void folder_put(char *buf, size_t n, size_t *len, const char *name)
{
    size_t k = strlen(name);
    if (*len + k + 2 > n) return;
    memcpy(buf + *len, name, k);
    *len += k;
    buf[(*len)++] = ' ';
    buf[*len] = '\0';
}

void folder_outputs(const deck_t *d, int what, char *buf, size_t n)
{
    size_t len = 0;
    int k;
    char name[64];
    if (n == 0) return;
    buf[0] = '\0';
    folder_put(buf, n, &len, "deck.echo");
    folder_put(buf, n, &len, "run.info");
    folder_put(buf, n, &len, "summary.dat");
    if (what == FOLDER_SWEEP) {
        folder_put(buf, n, &len, "sweep.dat");
        if (d->sliding && deck_sweep_find(d, "V_HAT") >= 0)
            folder_put(buf, n, &len, "sweep-W_vs_V.dat");
        if (d->sliding && deck_sweep_find(d, "MU_T") >= 0)
            folder_put(buf, n, &len, "sweep-W_vs_MU.dat");
    } else {
        folder_put(buf, n, &len, "profile.dat");
        if (d->approach && !d->sliding) folder_put(buf, n, &len, "approach.dat");
        if (d->sliding) {
            folder_put(buf, n, &len, "history.dat");
            folder_put(buf, n, &len, "cycles.dat");
            if (d->nsnap + d->nsnapx > 0) folder_put(buf, n, &len, "snapshots.dat");
            folder_put(buf, n, &len, "checkpoint");
            folder_put(buf, n, &len, "checkpoint.end");
            if (d->cyc_check & DECK_CHECK_MESH) folder_put(buf, n, &len, FOLDER_COMPANION);
        }
        for (k = 0; k < d->nvtk; k++) {
            snprintf(name, sizeof name, "field-%06ld.vtk", (long)d->vtk[k]);
            folder_put(buf, n, &len, name);
        }
        if (d->nvtk > 0) folder_put(buf, n, &len, "fields.pvd");
        if (what == FOLDER_TASK) folder_put(buf, n, &len, "status");
    }
    if (len > 0) buf[len - 1] = '\0';   /* no blank at the end */
}

/* "field-" six digits or more ".vtk": a field file's name. */
static int folder_is_field(const char *s)
{
    size_t i = 6, len = strlen(s);
    if (strncmp(s, "field-", 6) || len < 16 || strcmp(s + len - 4, ".vtk")) return 0;
    for (; i < len - 4; i++)
        if (!isdigit((unsigned char)s[i])) return 0;
    return 1;
}

/* One of the names a run writes (field files included). */
static int folder_is_ours(const char *s)
{
    int k;
    for (k = 0; k < NNAME; k++)
        if (!strcmp(s, folder_names[k])) return 1;
    return folder_is_field(s);
}

/* ".NAME.PID.tmp" of one of recip's names and of another process than
 * this one: a temporary file out_open made, whose writer is gone. */
static int folder_is_debris(const char *s)
{
    char name[256];
    size_t len = strlen(s), dot;
    if (len < 8 || s[0] != '.' || strcmp(s + len - 4, ".tmp") || len - 4 >= sizeof name)
        return 0;
    for (dot = len - 5; dot > 1 && isdigit((unsigned char)s[dot]); dot--)
        ;
    if (s[dot] != '.' || dot == len - 5) return 0;    /* no ".PID" */
    if (strtol(s + dot + 1, NULL, 10) == (long)getpid()) return 0;
    memcpy(name, s + 1, dot - 1);
    name[dot - 1] = '\0';
    return folder_is_ours(name);
}

/* Remove DIR/NAME: a file, or nothing there.  A folder under that name
 * is not recip's and stays.  0, or -1 with errno and the path. */
static int folder_rm(const char *dir, const char *name, char *path, size_t n)
{
    snprintf(path, n, "%s/%s", dir, name);
    if (!unlink(path) || errno == ENOENT || errno == EISDIR) return 0;
    return -1;
}

/* The files in dir for which remove_it(name) is true are removed (a folder
 * that cannot be read has none).  0, or -1 with errno and the path. */
static int folder_sweep(const char *dir, int (*remove_it)(const char *), char *path,
                        size_t n)
{
    DIR *dp = opendir(dir);
    struct dirent *e;
    int rc = 0;
    if (!dp) return 0;
    while (!rc && (e = readdir(dp)))
        if (remove_it(e->d_name)) rc = folder_rm(dir, e->d_name, path, n);
    closedir(dp);
    return rc;
}

/* A companion's folder (check-mesh/): what a run writes, the debris,
 * then the folder if nothing else is left in it. */
static int folder_clean_companion(const char *dir, char *path, size_t n)
{
    char sub[4200];
    snprintf(sub, sizeof sub, "%s/%s", dir, FOLDER_COMPANION);
    sub[strlen(sub) - 1] = '\0';
    if (folder_sweep(sub, folder_is_ours, path, n) ||
        folder_sweep(sub, folder_is_debris, path, n))
        return -1;
    rmdir(sub);                       /* not empty: someone else's files stay */
    return 0;
}

/* The names DIR/run.info lists on its `output` lines (not the "# earlier:"
 * ones), blank-separated, malloc'd; NULL when there is no run.info (or no
 * memory); *none set when it lists none. */
static char *folder_listed(const char *dir, int *none)
{
    char path[4200], line[1200], key[16], val[1024];
    size_t len = 0, cap = 0;
    char *list = NULL;
    FILE *f;
    *none = 1;
    snprintf(path, sizeof path, "%s/run.info", dir);
    if (!(f = fopen(path, "r"))) return NULL;
    if (!(list = calloc(1, 1))) { fclose(f); return NULL; }
    while (fgets(line, sizeof line, f)) {
        size_t k;
        char *nl;
        if (line[0] == '#' || sscanf(line, "%15s %1023s", key, val) != 2 || strcmp(key, "output"))
            continue;
        k = strlen(val);
        if (len + k + 2 > cap) {
            cap = 2 * (len + k + 2);
            if (!(nl = realloc(list, cap))) break;
            list = nl;
        }
        memcpy(list + len, val, k);
        len += k;
        list[len++] = ' ';
        list[len] = '\0';
        *none = 0;
    }
    fclose(f);
    return list;
}

int folder_clean(const char *dir, int keep, char *path, size_t n)
{
    int none, rc = 0;
    char *list = keep ? NULL : folder_listed(dir, &none), *s, *save = NULL;
    struct stat st;
    char sub[4200];
    if (list && none) {               /* an older recip's run.info */
        int k;
        for (k = 0; k < NNAME && !rc; k++)
            if (strcmp(folder_names[k], "deck.echo") && strcmp(folder_names[k], "run.info"))
                rc = folder_rm(dir, folder_names[k], path, n);
        if (!rc) rc = folder_sweep(dir, folder_is_field, path, n);
        if (!rc) rc = folder_clean_companion(dir, path, n);
    } else if (list)
        for (s = strtok_r(list, " ", &save); s && !rc; s = strtok_r(NULL, " ", &save)) {
            if (!strcmp(s, FOLDER_COMPANION)) rc = folder_clean_companion(dir, path, n);
            else if (folder_is_ours(s) && strcmp(s, "deck.echo") && strcmp(s, "run.info"))
                rc = folder_rm(dir, s, path, n);
        }
    free(list);
    if (!rc) rc = folder_sweep(dir, folder_is_debris, path, n);
    snprintf(sub, sizeof sub, "%s/%s", dir, FOLDER_COMPANION);
    if (!rc && !stat(sub, &st) && S_ISDIR(st.st_mode)) {
        sub[strlen(sub) - 1] = '\0';
        rc = folder_sweep(sub, folder_is_debris, path, n);
    }
    return rc;
}
