/* CSV rows of a block of columns, module frontwheel._csv (see setup.py; the Python interface is
 * frontwheel._csvfmt, which prepares the columns and documents the format).
 *
 * A float cell is exactly what Python's '%.10g' % (v + 0.0) writes for a finite double v, and empty
 * where v is NaN or infinite.  The ten digits come from an exact computation wherever it fits in 128-bit
 * integers (1e-18 <= |v| < 2**64: every value a sweep writes but residues below 1e-18), else from the
 * C library's snprintf (correctly rounded in glibc and the tests check it; its locale's decimal point
 * written as '.'):
 *
 *   The digits are D = round(|v| 10^k), ties to even, with k chosen so that 10^9 <= |v| 10^k < 10^10
 *   (from a table of the smallest doubles >= 10^j, exactly); the decimal exponent is X = 9 - k (X + 1
 *   if D rounds up to 10^10).  For 0 <= k <= 22, 10^k is a double and |v| 10^k one rounding in double
 *   arithmetic, within 2^-20 of the exact product: rounded to an integer it is D, unless it lies within
 *   2^-18 of a half-way point.  There, and for the other k, integers: |v| = m 2^e (m < 2^53); for k >= 0,
 *   |v| 10^k = m 5^k / 2^n with n = -(e + k) > 0, a 116-bit product and a shift, the remainder against
 *   2^(n-1) deciding the rounding; for k < 0, |v| 10^k = m 2^e / 10^-k, a 64-bit division and its
 *   remainder.
 *
 * '%.10g' then writes D's digits without trailing zeros in fixed notation if -4 <= X < 10 ("0.00123",
 * "12345.6789"), else as d.ddde+XX (at least two exponent digits).  Integer cells are decimal; text cells
 * are copied from a table of cells already quoted (by Python's csv module).  Cells are separated by ','
 * and rows end in "\r\n", as csv.writer's default dialect.  The GIL is released while the rows are
 * formatted, on one or two threads (each a contiguous run of rows, the same bytes either way). */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
#else
#include <pthread.h>
#endif

/* The exact shortcut needs 128-bit integers (GCC, Clang), a little-endian machine and double arithmetic as IEEE
 * 754 has it (no excess precision, no -ffast-math); without them every float cell is snprintf's. */
#if defined(__SIZEOF_INT128__) && defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ && \
    FLT_EVAL_METHOD == 0 && !defined(__FAST_MATH__)
#define CSV_SHORTCUT 1
typedef unsigned __int128 u128;
#else
#define CSV_SHORTCUT 0
#endif

#define CELL_MAX 32 /* the longest float or integer cell, with room to spare ("-1.234567891e-308" is 17) */

static const uint64_t POW10[20] = {
    UINT64_C(1), UINT64_C(10), UINT64_C(100), UINT64_C(1000), UINT64_C(10000), UINT64_C(100000),
    UINT64_C(1000000), UINT64_C(10000000), UINT64_C(100000000), UINT64_C(1000000000), UINT64_C(10000000000),
    UINT64_C(100000000000), UINT64_C(1000000000000), UINT64_C(10000000000000), UINT64_C(100000000000000),
    UINT64_C(1000000000000000), UINT64_C(10000000000000000), UINT64_C(100000000000000000),
    UINT64_C(1000000000000000000), UINT64_C(10000000000000000000)};

static const char PAIRS[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

#if CSV_SHORTCUT
static const uint64_t POW5[28] = {
    UINT64_C(1), UINT64_C(5), UINT64_C(25), UINT64_C(125), UINT64_C(625), UINT64_C(3125), UINT64_C(15625),
    UINT64_C(78125), UINT64_C(390625), UINT64_C(1953125), UINT64_C(9765625), UINT64_C(48828125),
    UINT64_C(244140625), UINT64_C(1220703125), UINT64_C(6103515625), UINT64_C(30517578125),
    UINT64_C(152587890625), UINT64_C(762939453125), UINT64_C(3814697265625), UINT64_C(19073486328125),
    UINT64_C(95367431640625), UINT64_C(476837158203125), UINT64_C(2384185791015625),
    UINT64_C(11920928955078125), UINT64_C(59604644775390625), UINT64_C(298023223876953125),
    UINT64_C(1490116119384765625), UINT64_C(7450580596923828125)};

/* floor(|v| 10^k) in *q and whether |v| 10^k rounds up from it (ties to even) in *up, for |v| = m 2^e;
 * 0 where it does not fit this method. */
static int scaled(uint64_t m, int e, int k, uint64_t *q, int *up)
{
    if (k >= 0) {
        int n = -(e + k);
        if (k > 27 || n < 1 || n > 127)
            return 0;
        u128 p = (u128)m * POW5[k], half = (u128)1 << (n - 1);
        u128 whole = p >> n, rem = p & ((half << 1) - 1);
        if (whole >> 64)
            return 0;
        *q = (uint64_t)whole;
        *up = rem + (*q & 1) > half; /* rem > half, or rem == half and q odd (branch-free: the data decide) */
        return 1;
    }
    int j = -k;
    uint64_t num, den;
    if (j > 19)
        return 0;
    if (e >= 0) {
        if (e > 11) /* (m has 53 bits: num < 2^64) */
            return 0;
        num = m << e, den = POW10[j];
    } else {
        if (-e > 63 || POW10[j] > (UINT64_MAX >> -e))
            return 0;
        num = m, den = POW10[j] << -e;
    }
    uint64_t rem = num % den, rest = den - rem; /* rest: how far above num the next multiple of den is */
    *q = num / den;
    *up = rem + (*q & 1) > rest;
    return 1;
}

/* The smallest double >= 10^j, j = -18 ... 20: X = floor(log10 |v|) is x or x + 1 for x = floor(E log10 2),
 * and |v| >= CEIL10[x + 1] says which, exactly. */
#define CEIL10_MIN (-18)
static const double POW10D[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                  1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
static const double CEIL10[39] = {
    0x1.2725dd1d243acp-60, 0x1.70ef54646d497p-57, 0x1.cd2b297d889bdp-54, 0x1.203af9ee75616p-50,
    0x1.6849b86a12b9cp-47, 0x1.c25c268497682p-44, 0x1.19799812dea12p-40, 0x1.5fd7fe1796496p-37,
    0x1.b7cdfd9d7bdbbp-34, 0x1.12e0be826d695p-30, 0x1.5798ee2308c3ap-27, 0x1.ad7f29abcaf49p-24,
    0x1.0c6f7a0b5ed8ep-20, 0x1.4f8b588e368f1p-17, 0x1.a36e2eb1c432dp-14, 0x1.0624dd2f1a9fcp-10,
    0x1.47ae147ae147bp-7, 0x1.999999999999ap-4, 0x1.0000000000000p+0, 0x1.4000000000000p+3,
    0x1.9000000000000p+6, 0x1.f400000000000p+9, 0x1.3880000000000p+13, 0x1.86a0000000000p+16,
    0x1.e848000000000p+19, 0x1.312d000000000p+23, 0x1.7d78400000000p+26, 0x1.dcd6500000000p+29,
    0x1.2a05f20000000p+33, 0x1.74876e8000000p+36, 0x1.d1a94a2000000p+39, 0x1.2309ce5400000p+43,
    0x1.6bcc41e900000p+46, 0x1.c6bf526340000p+49, 0x1.1c37937e08000p+53, 0x1.6345785d8a000p+56,
    0x1.bc16d674ec800p+59, 0x1.158e460913d00p+63, 0x1.5af1d78b58c40p+66};

/* The ten digits D (10^9 <= D < 10^10) and exponent X of |v| = m 2^e, 10^9 <= |v| 10^(9-x) < 10^10, in
 * integers; 0 where they do not fit. */
static int digits10_exact(uint64_t m, int e, int x, uint64_t *D, int *X)
{
    uint64_t q;
    int up;
    if (!scaled(m, e, 9 - x, &q, &up) || q < POW10[9] || q >= POW10[10])
        return 0;
    q += (uint64_t)up;
    if (q == POW10[10]) /* rounded up to the next power of ten */
        q = POW10[9], x++;
    *D = q, *X = x;
    return 1;
}

/* The ten digits D (10^9 <= D < 10^10) and decimal exponent X of '%.9e' of the positive finite double
 * with these bits; 0 where the shortcut does not apply. */
static inline int digits10(uint64_t bits, uint64_t *D, int *X)
{
    int be = (int)(bits >> 52);
    if (be == 0) /* subnormal */
        return 0;
    int E = be - 1023; /* 2^E <= |v| < 2^(E+1) */
    /* floor(E log10 2) (>> of a negative int is arithmetic, a floor, in GCC and Clang) */
    int x = (E * 78913) >> 18;
    if (x < CEIL10_MIN - 1 || x > 19)
        return 0;
    double a;
    memcpy(&a, &bits, sizeof a);
    x += a >= CEIL10[x + 1 - CEIL10_MIN];
    int k = 9 - x;
    if (k >= 0 && k <= 22) {
        /* |v| 10^k in double arithmetic: one rounding (10^k is exact), so s is within half an ulp (2^-20
         * here) of the exact product, and r, s rounded to an integer (adding and taking away 2^52), is the
         * exact product's D unless s is within 2^-18 of a half-way point: there the integers decide */
        double s = a * POW10D[k], r = (s + 0x1p52) - 0x1p52;
        if (0.5 - fabs(s - r) > 0x1p-18) {
            uint64_t q = (uint64_t)(int64_t)r;
            if (q == POW10[10]) /* rounded up to the next power of ten */
                q = POW10[9], x++;
            *D = q, *X = x;
            return 1;
        }
    }
    return digits10_exact((bits & ((UINT64_C(1) << 52) - 1)) | (UINT64_C(1) << 52), be - 1075, x, D, X);
}
#endif

/* snprintf's '%.10g', with whatever decimal point the C locale gives written as '.'. */
static char *g10_libc(char *p, double v)
{
    char tmp[64];
    int len = snprintf(tmp, sizeof tmp, "%.10g", v);
    int point = 0;
    for (int i = 0; i < len; i++) {
        char c = tmp[i];
        if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == 'e') {
            *p++ = c;
            point = 0;
        } else if (!point) {
            *p++ = '.';
            point = 1;
        }
    }
    return p;
}

/* '%.10g' % (v + 0.0) at p (nothing for NaN or inf); returns the end. */
static char *g10(char *p, double v, int shortcut)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    uint64_t mag = bits & ~(UINT64_C(1) << 63);
    if (mag >= UINT64_C(0x7ff0000000000000)) /* NaN, inf */
        return p;
    if (mag == 0) { /* +0 and -0 (-0.0 + 0.0 is +0) */
        *p++ = '0';
        return p;
    }
#if CSV_SHORTCUT
    uint64_t D;
    int X;
    if (!shortcut || !digits10(mag, &D, &X))
        return g10_libc(p, v);
    /* The ten digits as ASCII in two integers, the first digit in the lowest byte (the machine is
     * little-endian: stored, their bytes are the text), laid out in registers and stored 8 bytes at a time:
     * each cell may write up to 17 bytes from its start, within its CELL_MAX; what lands past its end is
     * overwritten by what follows, or left past the text's end. */
    uint32_t lo = (uint32_t)(D % 100000000u), hi = (uint32_t)(D / 100000000u); /* 8 digits, 2 digits */
    uint64_t x = (uint64_t)(lo / 10000u) | ((uint64_t)(lo % 10000u) << 32); /* 4 digits in each 32 bits */
    uint64_t y = ((x * 10486u) >> 20) & UINT64_C(0x0000007F0000007F);      /* / 100 in each */
    x = y | ((x - y * 100u) << 16);                                          /* 2 digits in each 16 bits */
    y = ((x * 103u) >> 10) & UINT64_C(0x000F000F000F000F);                  /* / 10 in each */
    x = (y | ((x - y * 10u) << 8)) | UINT64_C(0x3030303030303030);          /* a digit a byte */
    uint16_t pair;
    memcpy(&pair, PAIRS + 2 * hi, 2);
    uint64_t head = pair | (x << 16), tail = x >> 48; /* digits 1-8, digits 9-10 */
    uint64_t zeros = x ^ UINT64_C(0x3030303030303030); /* digits 3-10, '0' as 0 */
    int nd = zeros ? 10 - __builtin_clzll(zeros) / 8 : 2 - (pair >> 8 == '0');
    uint64_t w0, w1;
    *p = '-';
    p += bits >> 63;
    if (X >= -4 && X < 0) { /* "0." and -X - 1 zeros, then the digits */
        int lead = 1 - X;  /* 2 ... 5 bytes */
        w0 = (UINT64_C(0x303030302E30) & ((UINT64_C(1) << (8 * lead)) - 1)) | (head << (8 * lead));
        w1 = (head >> (64 - 8 * lead)) | (tail << (8 * lead));
        memcpy(p, &w0, 8);
        memcpy(p + 8, &w1, 8);
        return p + lead + nd;
    }
    /* the digits with '.' after the first (exponent form) or after X + 1 (fixed) */
    int point = X >= 0 && X < 10 ? X + 1 : 1;
    if (point < 8) {
        uint64_t low = (UINT64_C(1) << (8 * point)) - 1;
        w0 = (head & low) | ((uint64_t)'.' << (8 * point)) | ((head << 8) & ~(low << 8));
        w1 = (head >> 56) | (tail << 8);
    } else { /* '.' among the last three digits */
        uint64_t low = (UINT64_C(1) << (8 * (point - 8))) - 1;
        w0 = head;
        w1 = (tail & low) | ((uint64_t)'.' << (8 * (point - 8))) | ((tail & ~low) << 8);
    }
    memcpy(p, &w0, 8);
    memcpy(p + 8, &w1, 8);
    p += nd > point ? nd + 1 : point;
    if (X >= 0 && X < 10)
        return p;
    p[0] = 'e';
    p[1] = X < 0 ? '-' : '+';
    int ax = X < 0 ? -X : X;
    p += 2;
    if (ax >= 100)
        *p++ = (char)('0' + ax / 100), ax %= 100;
    memcpy(p, PAIRS + 2 * ax, 2);
    p += 2;
    return p;
#else
    (void)shortcut;
    return g10_libc(p, v);
#endif
}

static char *int_cell(char *p, int64_t v)
{
    char tmp[24];
    int n = 0;
    uint64_t u = v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v;
    do {
        tmp[n++] = (char)('0' + u % 10);
        u /= 10;
    } while (u);
    if (v < 0)
        *p++ = '-';
    while (n)
        *p++ = tmp[--n];
    return p;
}

/* --- the block ------------------------------------------------------------------------------------ */

typedef struct {
    char kind;            /* 'g' float64, 'd' int64, 's' text */
    const double *f;
    const int64_t *i;
    const int64_t *codes; /* text: the table entry of each row; NULL: entry 0 on every row */
    const char **text;    /* text: the table's cells, already quoted */
    Py_ssize_t *text_len;
} Column;

typedef struct {
    const Column *cols;
    Py_ssize_t ncols, start, stop, row_max;
    int shortcut;
    char *buf;
    size_t len, cap;
    int failed; /* out of memory */
} Part;

static void format_part(Part *w)
{
    size_t need = (size_t)w->row_max;
    for (Py_ssize_t r = w->start; r < w->stop; r++) {
        if (w->cap - w->len < need) {
            size_t cap = 2 * w->cap + need;
            char *grown = realloc(w->buf, cap);
            if (!grown) {
                w->failed = 1;
                return;
            }
            w->buf = grown, w->cap = cap;
        }
        char *p = w->buf + w->len;
        for (Py_ssize_t c = 0; c < w->ncols; c++) {
            const Column *col = &w->cols[c];
            if (c)
                *p++ = ',';
            if (col->kind == 'g') {
                p = g10(p, col->f[r], w->shortcut);
            } else if (col->kind == 'd') {
                p = int_cell(p, col->i[r]);
            } else {
                int64_t t = col->codes ? col->codes[r] : 0;
                memcpy(p, col->text[t], (size_t)col->text_len[t]);
                p += col->text_len[t];
            }
        }
        *p++ = '\r';
        *p++ = '\n';
        w->len = (size_t)(p - w->buf);
    }
}

#ifdef _WIN32
static DWORD WINAPI part_thread(LPVOID arg)
{
    format_part((Part *)arg);
    return 0;
}
#else
static void *part_thread(void *arg)
{
    format_part((Part *)arg);
    return NULL;
}
#endif

/* Format parts[0..nparts) (parts[1], if any, on a thread of its own); 0 if that thread could not start. */
static void format_parts(Part *parts, int nparts)
{
    if (nparts == 2) {
#ifdef _WIN32
        HANDLE h = CreateThread(NULL, 0, part_thread, &parts[1], 0, NULL);
        if (h) {
            format_part(&parts[0]);
            WaitForSingleObject(h, INFINITE);
            CloseHandle(h);
            return;
        }
#else
        pthread_t th;
        if (pthread_create(&th, NULL, part_thread, &parts[1]) == 0) {
            format_part(&parts[0]);
            pthread_join(th, NULL);
            return;
        }
#endif
    }
    for (int k = 0; k < nparts; k++) /* one thread (or the second could not start) */
        format_part(&parts[k]);
}

static int get_buffer(PyObject *obj, Py_buffer *view, Py_ssize_t itemsize, const char *what, Py_ssize_t c)
{
    if (PyObject_GetBuffer(obj, view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0)
        return -1;
    if (view->itemsize != itemsize || view->ndim != 1) {
        PyErr_Format(PyExc_TypeError, "column %zd: expected a contiguous 1-d array of %s", c, what);
        PyBuffer_Release(view);
        return -1;
    }
    return 0;
}

PyDoc_STRVAR(format_rows_doc,
"format_rows(kinds, columns, threads=1, shortcut=True) -> str\n\n"
"CSV rows of a block (see frontwheel._csvfmt.format_rows, which prepares the arguments).  kinds: one\n"
"letter a column, 'g' (columns[c] a contiguous float64 buffer), 'd' (int64 buffer) or 's' (a tuple\n"
"(codes, cells): codes an int64 buffer of indices into cells, or None for cells[0] on every row; cells\n"
"a sequence of bytes, each a cell as written, quoted).  threads: 1 or 2.  shortcut=False writes every\n"
"float cell with snprintf (for the tests).");

static PyObject *format_rows(PyObject *self, PyObject *args, PyObject *kwargs)
{
    static char *keywords[] = {"kinds", "columns", "threads", "shortcut", NULL};
    const char *kinds;
    Py_ssize_t ncols;
    PyObject *columns, *result = NULL;
    int threads = 1, shortcut = 1;
    (void)self;
    if (!PyArg_ParseTupleAndKeywords(args, kwargs, "s#O|ip:format_rows", keywords, &kinds, &ncols, &columns,
                                     &threads, &shortcut))
        return NULL;
    PyObject *cols_seq = PySequence_Fast(columns, "columns: expected a sequence");
    if (!cols_seq)
        return NULL;
    if (PySequence_Fast_GET_SIZE(cols_seq) != ncols || ncols == 0) {
        PyErr_SetString(PyExc_ValueError, "columns: one a kind, at least one");
        Py_DECREF(cols_seq);
        return NULL;
    }
    Column *cols = PyMem_Calloc((size_t)ncols, sizeof(Column));
    Py_buffer *views = PyMem_Calloc((size_t)(2 * ncols), sizeof(Py_buffer)); /* data, codes */
    char *held = PyMem_Calloc((size_t)(2 * ncols), 1);
    PyObject **tables = PyMem_Calloc((size_t)ncols, sizeof(PyObject *)); /* the cells, held while formatting */
    Part parts[2];
    memset(parts, 0, sizeof parts);
    Py_ssize_t n = -1, row_max = 2 + ncols - 1;
    int ascii = 1;
    if (!cols || !views || !held || !tables) {
        PyErr_NoMemory();
        goto done;
    }
    for (Py_ssize_t c = 0; c < ncols; c++) {
        PyObject *obj = PySequence_Fast_GET_ITEM(cols_seq, c);
        Column *col = &cols[c];
        Py_ssize_t len = -1;
        col->kind = kinds[c];
        if (col->kind == 'g' || col->kind == 'd') {
            if (get_buffer(obj, &views[2 * c], 8, col->kind == 'g' ? "float64" : "int64", c) < 0)
                goto done;
            held[2 * c] = 1;
            const char *fmt = views[2 * c].format;
            if (col->kind == 'g' ? strcmp(fmt, "d") != 0 : !(strcmp(fmt, "q") == 0 || strcmp(fmt, "l") == 0)) {
                PyErr_Format(PyExc_TypeError, "column %zd: expected %s, got buffer format '%s'", c,
                             col->kind == 'g' ? "float64" : "int64", fmt);
                goto done;
            }
            col->f = views[2 * c].buf, col->i = views[2 * c].buf;
            len = views[2 * c].shape[0];
            row_max += CELL_MAX;
        } else if (col->kind == 's') {
            PyObject *codes, *cells;
            if (!PyTuple_Check(obj) || PyTuple_GET_SIZE(obj) != 2) {
                PyErr_Format(PyExc_TypeError, "column %zd: expected a tuple (codes, cells)", c);
                goto done;
            }
            codes = PyTuple_GET_ITEM(obj, 0), cells = PyTuple_GET_ITEM(obj, 1);
            if (!(tables[c] = PySequence_Tuple(cells)))
                goto done;
            Py_ssize_t ncells = PyTuple_GET_SIZE(tables[c]), widest = 0;
            if (ncells == 0 && codes == Py_None) {
                PyErr_Format(PyExc_ValueError, "column %zd: no cells", c);
                goto done;
            }
            col->text = PyMem_Calloc((size_t)ncells + 1, sizeof(char *));
            col->text_len = PyMem_Calloc((size_t)ncells + 1, sizeof(Py_ssize_t));
            if (!col->text || !col->text_len) {
                PyErr_NoMemory();
                goto done;
            }
            for (Py_ssize_t t = 0; t < ncells; t++) {
                PyObject *cell = PyTuple_GET_ITEM(tables[c], t);
                if (!PyBytes_Check(cell)) {
                    PyErr_Format(PyExc_TypeError, "column %zd: cell %zd is not bytes", c, t);
                    goto done;
                }
                col->text[t] = PyBytes_AS_STRING(cell), col->text_len[t] = PyBytes_GET_SIZE(cell);
                widest = col->text_len[t] > widest ? col->text_len[t] : widest;
                for (Py_ssize_t b = 0; b < col->text_len[t]; b++)
                    ascii &= (unsigned char)col->text[t][b] < 0x80;
            }
            row_max += widest;
            if (codes != Py_None) {
                if (get_buffer(codes, &views[2 * c + 1], 8, "int64 codes", c) < 0)
                    goto done;
                held[2 * c + 1] = 1;
                col->codes = views[2 * c + 1].buf;
                len = views[2 * c + 1].shape[0];
                for (Py_ssize_t r = 0; r < len; r++)
                    if (col->codes[r] < 0 || col->codes[r] >= ncells) {
                        PyErr_Format(PyExc_ValueError, "column %zd, row %zd: code %lld is not a cell's",
                                     c, r, (long long)col->codes[r]);
                        goto done;
                    }
            }
        } else {
            PyErr_Format(PyExc_ValueError, "kind '%c' of column %zd: expected 'g', 'd' or 's'", kinds[c], c);
            goto done;
        }
        if (len >= 0) {
            if (n >= 0 && len != n) {
                PyErr_Format(PyExc_ValueError, "column %zd has %zd rows, an earlier one %zd", c, len, n);
                goto done;
            }
            n = len;
        }
    }
    if (n < 0) {
        PyErr_SetString(PyExc_ValueError, "no column gives the number of rows");
        goto done;
    }
    int nparts = threads >= 2 && n >= 2 ? 2 : 1;
    for (int k = 0; k < nparts; k++) {
        Part *w = &parts[k];
        w->cols = cols, w->ncols = ncols, w->row_max = row_max, w->shortcut = shortcut;
        w->start = n * k / nparts, w->stop = n * (k + 1) / nparts;
        /* a first guess (12 bytes a cell); the part grows as it needs */
        w->cap = (size_t)(w->stop - w->start) * (size_t)(12 * ncols + 2) + (size_t)row_max;
        if (!(w->buf = malloc(w->cap))) {
            PyErr_NoMemory();
            goto done;
        }
    }
    Py_BEGIN_ALLOW_THREADS
    format_parts(parts, nparts);
    Py_END_ALLOW_THREADS
    size_t total = 0;
    for (int k = 0; k < nparts; k++) {
        if (parts[k].failed) {
            PyErr_NoMemory();
            goto done;
        }
        total += parts[k].len;
    }
    if (total > (size_t)PY_SSIZE_T_MAX) {
        PyErr_NoMemory();
        goto done;
    }
    if (ascii) {
        result = PyUnicode_New((Py_ssize_t)total, 127);
        if (result) {
            char *out = (char *)PyUnicode_DATA(result);
            for (int k = 0; k < nparts; k++)
                memcpy(out, parts[k].buf, parts[k].len), out += parts[k].len;
        }
    } else {
        if (nparts == 2) { /* one UTF-8 text: the second part after the first */
            char *joined = realloc(parts[0].buf, total ? total : 1);
            if (!joined) {
                PyErr_NoMemory();
                goto done;
            }
            parts[0].buf = joined;
            memcpy(joined + parts[0].len, parts[1].buf, parts[1].len);
        }
        result = PyUnicode_DecodeUTF8(parts[0].buf, (Py_ssize_t)total, "strict");
    }
done:
    for (int k = 0; k < 2; k++)
        free(parts[k].buf);
    if (views && held)
        for (Py_ssize_t b = 0; b < 2 * ncols; b++)
            if (held[b])
                PyBuffer_Release(&views[b]);
    if (cols)
        for (Py_ssize_t c = 0; c < ncols; c++) {
            PyMem_Free((void *)cols[c].text);
            PyMem_Free(cols[c].text_len);
        }
    if (tables)
        for (Py_ssize_t c = 0; c < ncols; c++)
            Py_XDECREF(tables[c]);
    PyMem_Free(cols);
    PyMem_Free(views);
    PyMem_Free(held);
    PyMem_Free(tables);
    Py_DECREF(cols_seq);
    return result;
}

PyDoc_STRVAR(text_codes_doc,
"text_codes(texts) -> (codes, distinct)\n\n"
"A column of str as codes into its distinct texts: codes the int64 index of each row's text in distinct\n"
"(as bytes, native order), distinct the texts in order of first appearance.  TypeError for a text that\n"
"is not a str.");

static PyObject *text_codes(PyObject *self, PyObject *texts)
{
    (void)self;
    PyObject *seq = PySequence_Fast(texts, "expected a sequence of str");
    if (!seq)
        return NULL;
    Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
    PyObject **items = PySequence_Fast_ITEMS(seq), *last = NULL, *result = NULL;
    PyObject *codes = PyBytes_FromStringAndSize(NULL, n * (Py_ssize_t)sizeof(int64_t));
    PyObject *index = PyDict_New(), *distinct = PyList_New(0);
    if (!codes || !index || !distinct)
        goto done;
    int64_t *code = (int64_t *)PyBytes_AS_STRING(codes), last_code = 0;
    for (Py_ssize_t r = 0; r < n; r++) {
        PyObject *text = items[r];
        if (text != last) { /* (a run of one object, as a column of '' mostly is: no lookup) */
            PyObject *known = PyDict_GetItemWithError(index, text);
            if (known) {
                last_code = PyLong_AsLongLong(known);
            } else {
                if (PyErr_Occurred())
                    goto done;
                if (!PyUnicode_Check(text)) {
                    PyErr_Format(PyExc_TypeError, "expected str, got %.100s", Py_TYPE(text)->tp_name);
                    goto done;
                }
                last_code = PyList_GET_SIZE(distinct);
                PyObject *value = PyLong_FromLongLong(last_code);
                int failed = !value || PyDict_SetItem(index, text, value) < 0 || PyList_Append(distinct, text) < 0;
                Py_XDECREF(value);
                if (failed)
                    goto done;
            }
            last = text;
        }
        code[r] = last_code;
    }
    result = PyTuple_Pack(2, codes, distinct);
done:
    Py_XDECREF(codes);
    Py_XDECREF(index);
    Py_XDECREF(distinct);
    Py_DECREF(seq);
    return result;
}

PyDoc_STRVAR(shortcut_count_doc,
"shortcut_count(values) -> int\n\n"
"How many of the finite nonzero float64 values (a contiguous buffer) get their digits from the exact\n"
"shortcut, not from snprintf (for the tests: that the shortcut is what they check).");

static PyObject *shortcut_count(PyObject *self, PyObject *obj)
{
    Py_buffer view;
    Py_ssize_t count = 0;
    (void)self;
    if (get_buffer(obj, &view, 8, "float64", 0) < 0)
        return NULL;
    if (strcmp(view.format, "d") != 0) {
        PyBuffer_Release(&view);
        return PyErr_Format(PyExc_TypeError, "expected float64, got buffer format '%s'", view.format);
    }
#if CSV_SHORTCUT
    const double *v = view.buf;
    for (Py_ssize_t r = 0; r < view.shape[0]; r++) {
        uint64_t bits, D;
        int X;
        memcpy(&bits, &v[r], sizeof bits);
        bits &= ~(UINT64_C(1) << 63);
        count += bits != 0 && bits < UINT64_C(0x7ff0000000000000) && digits10(bits, &D, &X);
    }
#endif
    PyBuffer_Release(&view);
    return PyLong_FromSsize_t(count);
}

static PyMethodDef METHODS[] = {
    {"format_rows", (PyCFunction)(void (*)(void))format_rows, METH_VARARGS | METH_KEYWORDS, format_rows_doc},
    {"text_codes", text_codes, METH_O, text_codes_doc},
    {"shortcut_count", shortcut_count, METH_O, shortcut_count_doc},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef MODULE = {
    PyModuleDef_HEAD_INIT, "frontwheel._csv",
    "CSV rows of a block of columns, '%.10g' digits exact (see frontwheel._csvfmt).", -1, METHODS,
    NULL, NULL, NULL, NULL,
};

PyMODINIT_FUNC PyInit__csv(void)
{
    PyObject *m = PyModule_Create(&MODULE);
    if (m && PyModule_AddIntConstant(m, "SHORTCUT", CSV_SHORTCUT) < 0)
        Py_CLEAR(m);
    return m;
}
