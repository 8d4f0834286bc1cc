/* The planner's inner loops in C: the delete-relaxation heuristics (hadd/hFF with
 * preferred operators, hmax, LM-cut) over integer-indexed facts and relaxed
 * operators, and successor generation from a pre-condition index.
 *
 * The same algorithms as oacplan/planning/heuristics/relaxation.py and lm_cut.py
 * (which run when this module is not built); see their docstrings for the maths.  A
 * relaxed operator r has pre-conditions pre(r), adds add(r) and belongs to the real
 * operator owner(r), whose cost it shares.  A state is passed as the little-endian
 * bytes of the search's bitset (bit i = fact i holds).  Every function returns -1
 * for "unreachable in the relaxation" (h = infinity).
 *
 * LM-cut (Helmert & Domshlak 2009) follows Fast Downward's implementation: hmax
 * supporters are the pre-condition settled last; the goal zone is found backwards
 * over zero-cost operators; the cut is collected forwards from the state without
 * passing through an operator that reaches the goal zone; after each cut hmax is
 * updated incrementally from the operators whose cost fell.
 */

#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define INF INT32_MAX

typedef struct {
    int32_t cost;
    int32_t item;
    int64_t seq;
} Entry;

typedef struct {
    Entry *data;
    Py_ssize_t size, capacity;
    int64_t seq;
} Heap;

static int heap_less(const Entry *a, const Entry *b) {
    /* lowest cost first; among equal costs the latest pushed (a stack, as Fast
       Downward's bucket queue) */
    return a->cost < b->cost || (a->cost == b->cost && a->seq > b->seq);
}

static int heap_push(Heap *h, int32_t cost, int32_t item) {
    if (h->size == h->capacity) {
        Py_ssize_t cap = h->capacity ? 2 * h->capacity : 256;
        Entry *d = realloc(h->data, cap * sizeof(Entry));
        if (!d) return -1;
        h->data = d;
        h->capacity = cap;
    }
    Py_ssize_t i = h->size++;
    Entry e = {cost, item, h->seq++};
    while (i > 0) {
        Py_ssize_t parent = (i - 1) / 2;
        if (!heap_less(&e, &h->data[parent])) break;
        h->data[i] = h->data[parent];
        i = parent;
    }
    h->data[i] = e;
    return 0;
}

static Entry heap_pop(Heap *h) {
    Entry top = h->data[0];
    Entry last = h->data[--h->size];
    Py_ssize_t i = 0, n = h->size;
    while (1) {
        Py_ssize_t l = 2 * i + 1, r = l + 1, m = i;
        const Entry *best = &last;
        if (l < n && heap_less(&h->data[l], best)) { m = l; best = &h->data[l]; }
        if (r < n && heap_less(&h->data[r], best)) { m = r; }
        if (m == i) break;
        h->data[i] = h->data[m];
        i = m;
    }
    if (n) h->data[i] = last;
    return top;
}

/* Compressed sparse rows: row k is data[start[k] .. start[k + 1]). */
typedef struct {
    int32_t *start;
    int32_t *data;
} Rows;

typedef struct {
    PyObject_HEAD
    int32_t n_facts;      /* real facts; LM-cut adds two artificial ones */
    int32_t n_relaxed;    /* relaxed operators; LM-cut adds the goal operator */
    int32_t n_ops;        /* real operators (owners) */
    int32_t n_goal;
    int32_t *goal;
    Rows pre, add, users, achievers, by_owner;
    int32_t *owner;
    int32_t *op_cost;
    int32_t *no_pre; int32_t n_no_pre;
    /* work arrays */
    int32_t *fact_cost, *supporter, *unsat, *value, *op_mark, *owner_cost, *relaxed_cost;
    int32_t *lm_supporter, *lm_supporter_cost;
    char *status, *in_state;
    int32_t *stack;
    Heap heap;
} Relaxation;

static void rows_free(Rows *r) { free(r->start); free(r->data); }

static void relaxation_dealloc(Relaxation *self) {
    rows_free(&self->pre); rows_free(&self->add); rows_free(&self->users);
    rows_free(&self->achievers); rows_free(&self->by_owner);
    free(self->goal); free(self->owner); free(self->op_cost); free(self->no_pre);
    free(self->fact_cost); free(self->supporter); free(self->unsat); free(self->value);
    free(self->op_mark); free(self->owner_cost); free(self->relaxed_cost);
    free(self->lm_supporter); free(self->lm_supporter_cost);
    free(self->status); free(self->in_state); free(self->stack); free(self->heap.data);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

/* Read a list of int sequences into rows (n rows; extra rows appended empty). */
static int read_rows(PyObject *seq, Py_ssize_t n, Py_ssize_t rows, Rows *out) {
    Py_ssize_t total = 0;
    for (Py_ssize_t k = 0; k < n; k++) {
        PyObject *row = PySequence_Fast(PyList_GET_ITEM(seq, k), "expected sequences");
        if (!row) return -1;
        total += PySequence_Fast_GET_SIZE(row);
        Py_DECREF(row);
    }
    out->start = malloc((rows + 1) * sizeof(int32_t));
    out->data = malloc((total + 1) * sizeof(int32_t));
    if (!out->start || !out->data) { PyErr_NoMemory(); return -1; }
    Py_ssize_t at = 0;
    for (Py_ssize_t k = 0; k < rows; k++) {
        out->start[k] = (int32_t)at;
        if (k >= n) continue;
        PyObject *row = PySequence_Fast(PyList_GET_ITEM(seq, k), "expected sequences");
        if (!row) return -1;
        Py_ssize_t m = PySequence_Fast_GET_SIZE(row);
        for (Py_ssize_t j = 0; j < m; j++) {
            long v = PyLong_AsLong(PySequence_Fast_GET_ITEM(row, j));
            if (v == -1 && PyErr_Occurred()) { Py_DECREF(row); return -1; }
            out->data[at++] = (int32_t)v;
        }
        Py_DECREF(row);
    }
    out->start[rows] = (int32_t)at;
    return 0;
}

/* The transpose of rows (n_rows x n_cols) as rows over the columns. */
static int transpose(const Rows *in, int32_t n_rows, int32_t n_cols, Rows *out) {
    out->start = calloc(n_cols + 1, sizeof(int32_t));
    out->data = malloc((in->start[n_rows] + 1) * sizeof(int32_t));
    int32_t *fill = calloc(n_cols + 1, sizeof(int32_t));
    if (!out->start || !out->data || !fill) { free(fill); PyErr_NoMemory(); return -1; }
    for (int32_t r = 0; r < n_rows; r++)
        for (int32_t j = in->start[r]; j < in->start[r + 1]; j++) out->start[in->data[j] + 1]++;
    for (int32_t c = 0; c < n_cols; c++) out->start[c + 1] += out->start[c];
    for (int32_t r = 0; r < n_rows; r++)
        for (int32_t j = in->start[r]; j < in->start[r + 1]; j++) {
            int32_t c = in->data[j];
            out->data[out->start[c] + fill[c]++] = r;
        }
    free(fill);
    return 0;
}

static int read_ints(PyObject *seq, int32_t **out, Py_ssize_t *n) {
    PyObject *fast = PySequence_Fast(seq, "expected a sequence of ints");
    if (!fast) return -1;
    *n = PySequence_Fast_GET_SIZE(fast);
    *out = malloc((*n + 1) * sizeof(int32_t));
    if (!*out) { Py_DECREF(fast); PyErr_NoMemory(); return -1; }
    for (Py_ssize_t k = 0; k < *n; k++) {
        long v = PyLong_AsLong(PySequence_Fast_GET_ITEM(fast, k));
        if (v == -1 && PyErr_Occurred()) { Py_DECREF(fast); return -1; }
        (*out)[k] = (int32_t)v;
    }
    Py_DECREF(fast);
    return 0;
}

static int relaxation_init(Relaxation *self, PyObject *args, PyObject *kwds) {
    int n_facts;
    PyObject *pre, *add, *owner, *op_cost, *goal;
    if (!PyArg_ParseTuple(args, "iO!O!OOO", &n_facts, &PyList_Type, &pre, &PyList_Type,
                          &add, &owner, &op_cost, &goal))
        return -1;
    Py_ssize_t n_relaxed = PyList_GET_SIZE(pre), n, n_ops, n_goal;
    if (PyList_GET_SIZE(add) != n_relaxed) {
        PyErr_SetString(PyExc_ValueError, "pre and add differ in length");
        return -1;
    }
    self->n_facts = n_facts;
    self->n_relaxed = (int32_t)n_relaxed;
    if (read_ints(owner, &self->owner, &n) < 0 || read_ints(op_cost, &self->op_cost, &n_ops) < 0
        || read_ints(goal, &self->goal, &n_goal) < 0)
        return -1;
    self->n_ops = (int32_t)n_ops;
    self->n_goal = (int32_t)n_goal;
    int32_t F = n_facts + 2, R = (int32_t)n_relaxed + 1;   /* room for LM-cut's extras */
    if (read_rows(pre, n_relaxed, R, &self->pre) < 0 || read_rows(add, n_relaxed, R, &self->add) < 0)
        return -1;
    /* LM-cut's view: operators without pre-conditions get the artificial fact
       n_facts; the goal operator R-1 needs the goal facts and adds n_facts + 1.  The
       rows are rebuilt with those included. */
    {
        Rows p2, a2;
        int32_t total_p = self->pre.start[n_relaxed], total_a = self->add.start[n_relaxed];
        int32_t extra = 0;
        for (int32_t r = 0; r < n_relaxed; r++)
            if (self->pre.start[r] == self->pre.start[r + 1]) extra++;
        p2.start = malloc((R + 1) * sizeof(int32_t));
        p2.data = malloc((total_p + extra + n_goal + 2) * sizeof(int32_t));
        a2.start = malloc((R + 1) * sizeof(int32_t));
        a2.data = malloc((total_a + 2) * sizeof(int32_t));
        if (!p2.start || !p2.data || !a2.start || !a2.data) { PyErr_NoMemory(); return -1; }
        int32_t at = 0, bt = 0;
        for (int32_t r = 0; r < n_relaxed; r++) {
            p2.start[r] = at;
            if (self->pre.start[r] == self->pre.start[r + 1]) p2.data[at++] = n_facts;
            for (int32_t j = self->pre.start[r]; j < self->pre.start[r + 1]; j++)
                p2.data[at++] = self->pre.data[j];
            a2.start[r] = bt;
            for (int32_t j = self->add.start[r]; j < self->add.start[r + 1]; j++)
                a2.data[bt++] = self->add.data[j];
        }
        p2.start[R - 1] = at;
        if (n_goal == 0) p2.data[at++] = n_facts;
        for (int32_t g = 0; g < n_goal; g++) p2.data[at++] = self->goal[g];
        p2.start[R] = at;
        a2.start[R - 1] = bt;
        a2.data[bt++] = n_facts + 1;
        a2.start[R] = bt;
        rows_free(&self->pre); rows_free(&self->add);
        self->pre = p2; self->add = a2;
    }
    if (transpose(&self->pre, R, F, &self->users) < 0 ||
        transpose(&self->add, R, F, &self->achievers) < 0)
        return -1;
    {
        Rows own;
        own.start = malloc((R + 1) * sizeof(int32_t));
        own.data = malloc((R + 1) * sizeof(int32_t));
        if (!own.start || !own.data) { PyErr_NoMemory(); return -1; }
        for (int32_t r = 0; r <= R; r++) own.start[r] = r;
        for (int32_t r = 0; r < R - 1; r++) own.data[r] = self->owner[r];
        own.data[R - 1] = (int32_t)n_ops;   /* the goal operator owns itself */
        if (transpose(&own, R, (int32_t)n_ops + 1, &self->by_owner) < 0) { rows_free(&own); return -1; }
        rows_free(&own);
    }
    self->no_pre = malloc((n_relaxed + 1) * sizeof(int32_t));
    self->n_no_pre = 0;
    for (int32_t r = 0; r < n_relaxed; r++)
        if (self->pre.data[self->pre.start[r]] == n_facts && self->pre.start[r + 1] - self->pre.start[r] == 1)
            self->no_pre[self->n_no_pre++] = r;
    self->fact_cost = malloc(F * sizeof(int32_t));
    self->supporter = malloc(F * sizeof(int32_t));
    self->status = malloc(F);
    self->in_state = malloc(F);
    /* the goal zone's stack holds (fact, next achiever) pairs, a fact at most once */
    self->stack = malloc((2 * F + R + 1) * sizeof(int32_t));
    self->unsat = malloc(R * sizeof(int32_t));
    self->value = malloc(R * sizeof(int32_t));
    self->op_mark = calloc(n_ops + 2, sizeof(int32_t));
    self->owner_cost = malloc((n_ops + 2) * sizeof(int32_t));
    self->relaxed_cost = malloc(R * sizeof(int32_t));
    self->lm_supporter = malloc(R * sizeof(int32_t));
    self->lm_supporter_cost = malloc(R * sizeof(int32_t));
    if (!self->fact_cost || !self->supporter || !self->status || !self->in_state ||
        !self->stack || !self->unsat || !self->value || !self->op_mark ||
        !self->owner_cost || !self->relaxed_cost || !self->lm_supporter ||
        !self->lm_supporter_cost || !self->no_pre) {
        PyErr_NoMemory();
        return -1;
    }
    memset(&self->heap, 0, sizeof(Heap));
    return 0;
}

/* Fill in_state from the state's bytes; returns the number of facts set or -1. */
static int read_state(Relaxation *self, PyObject *state) {
    char *buffer;
    Py_ssize_t length;
    if (PyBytes_AsStringAndSize(state, &buffer, &length) < 0) return -1;
    memset(self->in_state, 0, self->n_facts + 2);
    int count = 0;
    for (Py_ssize_t b = 0; b < length; b++) {
        unsigned char byte = (unsigned char)buffer[b];
        while (byte) {
            int bit = __builtin_ctz(byte);
            int32_t f = (int32_t)(b * 8 + bit);
            if (f < self->n_facts) { self->in_state[f] = 1; count++; }
            byte &= byte - 1;
        }
    }
    return count;
}

/* hadd (use_max 0) or hmax (1) exploration of the real facts and relaxed operators
   (the LM-cut extras excluded), stopping once every goal is settled.  Fills
   fact_cost, supporter (the relaxed operator that gave each fact its cost, -1 for
   state facts) and value (each reached operator's cost plus its pre-conditions').
   Returns 0, or -1 on error. */
static int explore(Relaxation *self, int use_max) {
    int32_t F = self->n_facts, R = self->n_relaxed;
    Heap *heap = &self->heap;
    heap->size = 0;
    for (int32_t f = 0; f < F; f++) { self->fact_cost[f] = INF; self->supporter[f] = -1; }
    for (int32_t r = 0; r < R; r++) {
        int32_t n = self->pre.start[r + 1] - self->pre.start[r];
        self->unsat[r] = n;
        self->value[r] = self->op_cost[self->owner[r]];
    }
    int32_t goals_left = 0;
    for (int32_t g = 0; g < self->n_goal; g++) goals_left += !self->in_state[self->goal[g]];
    for (int32_t f = 0; f < F; f++)
        if (self->in_state[f]) {
            self->fact_cost[f] = 0;
            if (heap_push(heap, 0, f) < 0) return -1;
        }
    /* operators without pre-conditions: their artificial fact holds */
    for (int32_t k = 0; k < self->n_no_pre; k++) {
        int32_t r = self->no_pre[k];
        self->unsat[r] = 0;
        int32_t v = self->value[r];
        for (int32_t j = self->add.start[r]; j < self->add.start[r + 1]; j++) {
            int32_t g = self->add.data[j];
            if (v < self->fact_cost[g]) {
                self->fact_cost[g] = v; self->supporter[g] = r;
                if (heap_push(heap, v, g) < 0) return -1;
            }
        }
    }
    char *is_goal = self->status;
    memset(is_goal, 0, F + 2);
    for (int32_t g = 0; g < self->n_goal; g++) is_goal[self->goal[g]] = 1;
    while (heap->size && goals_left) {
        Entry e = heap_pop(heap);
        int32_t f = e.item;
        if (e.cost > self->fact_cost[f]) continue;
        if (is_goal[f] == 1) {
            is_goal[f] = 2;
            if (!self->in_state[f] && --goals_left == 0) break;
        }
        for (int32_t j = self->users.start[f]; j < self->users.start[f + 1]; j++) {
            int32_t r = self->users.data[j];
            if (r >= R) continue;   /* LM-cut's goal operator */
            if (use_max) {
                /* facts settle in cost order: the last pre-condition is the max */
                self->value[r] = e.cost + self->op_cost[self->owner[r]];
            } else {
                int64_t v = (int64_t)self->value[r] + e.cost;
                self->value[r] = v > INF - 1 ? INF - 1 : (int32_t)v;
            }
            if (--self->unsat[r]) continue;
            int32_t v = self->value[r];
            for (int32_t k = self->add.start[r]; k < self->add.start[r + 1]; k++) {
                int32_t g = self->add.data[k];
                if (v < self->fact_cost[g]) {
                    self->fact_cost[g] = v; self->supporter[g] = r;
                    if (heap_push(heap, v, g) < 0) return -1;
                }
            }
        }
    }
    return 0;
}

static PyObject *relaxation_ff(Relaxation *self, PyObject *state) {
    if (read_state(self, state) < 0 || explore(self, 0) < 0) return NULL;
    for (int32_t g = 0; g < self->n_goal; g++)
        if (self->fact_cost[self->goal[g]] == INF) return Py_BuildValue("(i[])", -1);
    /* the relaxed plan: best supporters backwards from the goals, each owner once */
    int32_t *stack = self->stack, top = 0;
    char *marked = self->status;
    memset(marked, 0, self->n_facts + 2);
    memset(self->op_mark, 0, (self->n_ops + 2) * sizeof(int32_t));
    for (int32_t g = 0; g < self->n_goal; g++) {
        int32_t f = self->goal[g];
        if (!self->in_state[f] && !marked[f]) { marked[f] = 1; stack[top++] = f; }
    }
    int64_t h = 0;
    PyObject *preferred = PyList_New(0);
    if (!preferred) return NULL;
    while (top) {
        int32_t f = stack[--top];
        int32_t r = self->supporter[f];
        if (r < 0) continue;
        int32_t o = self->owner[r];
        if (self->op_mark[o] != 2) {
            if (!self->op_mark[o]) h += self->op_cost[o];
            self->op_mark[o] = 1;
            /* preferred: all of r's pre-conditions hold in the state */
            if (self->value[r] == self->op_cost[o]) {
                int ok = 1;
                for (int32_t j = self->pre.start[r]; j < self->pre.start[r + 1]; j++) {
                    int32_t p = self->pre.data[j];
                    if (p < self->n_facts && !self->in_state[p]) { ok = 0; break; }
                }
                if (ok) {
                    self->op_mark[o] = 2;
                    PyObject *item = PyLong_FromLong(o);
                    if (!item || PyList_Append(preferred, item) < 0) {
                        Py_XDECREF(item); Py_DECREF(preferred); return NULL;
                    }
                    Py_DECREF(item);
                }
            }
        }
        for (int32_t j = self->pre.start[r]; j < self->pre.start[r + 1]; j++) {
            int32_t p = self->pre.data[j];
            if (p < self->n_facts && !self->in_state[p] && !marked[p]) {
                marked[p] = 1; stack[top++] = p;
            }
        }
    }
    PyObject *out = Py_BuildValue("(LN)", (long long)h, preferred);
    return out;
}

static PyObject *relaxation_hmax(Relaxation *self, PyObject *state) {
    if (read_state(self, state) < 0 || explore(self, 1) < 0) return NULL;
    int32_t h = 0;
    for (int32_t g = 0; g < self->n_goal; g++) {
        int32_t c = self->fact_cost[self->goal[g]];
        if (c == INF) return PyLong_FromLong(-1);
        if (c > h) h = c;
    }
    return PyLong_FromLong(h);
}

/* ---- LM-cut ---- */

enum { UNREACHED = 0, REACHED = 1, GOAL_ZONE = 2, BEFORE_GOAL_ZONE = 3 };

static int lm_enqueue(Relaxation *self, int32_t f, int32_t cost) {
    if (self->fact_cost[f] == INF || self->fact_cost[f] > cost) {
        self->fact_cost[f] = cost;
        return heap_push(&self->heap, cost, f);
    }
    return 0;
}

static int lm_first_exploration(Relaxation *self) {
    int32_t F = self->n_facts + 2, R = self->n_relaxed + 1, art = self->n_facts;
    Heap *heap = &self->heap;
    heap->size = 0;
    for (int32_t f = 0; f < F; f++) { self->fact_cost[f] = INF; self->status[f] = UNREACHED; }
    for (int32_t r = 0; r < R; r++) {
        self->unsat[r] = self->pre.start[r + 1] - self->pre.start[r];
        self->lm_supporter[r] = -1;
    }
    for (int32_t f = 0; f < self->n_facts; f++)
        if (self->in_state[f] && lm_enqueue(self, f, 0) < 0) return -1;
    if (lm_enqueue(self, art, 0) < 0) return -1;
    while (heap->size) {
        Entry e = heap_pop(heap);
        int32_t f = e.item;
        if (e.cost > self->fact_cost[f]) continue;
        self->status[f] = REACHED;
        for (int32_t j = self->users.start[f]; j < self->users.start[f + 1]; j++) {
            int32_t r = self->users.data[j];
            if (--self->unsat[r]) continue;
            self->lm_supporter[r] = f;
            self->lm_supporter_cost[r] = e.cost;
            int32_t target = e.cost + self->relaxed_cost[r];
            for (int32_t k = self->add.start[r]; k < self->add.start[r + 1]; k++)
                if (lm_enqueue(self, self->add.data[k], target) < 0) return -1;
        }
    }
    return 0;
}

static int lm_incremental(Relaxation *self, const int32_t *changed, int32_t n_changed) {
    Heap *heap = &self->heap;
    heap->size = 0;
    for (int32_t k = 0; k < n_changed; k++) {
        int32_t r = changed[k];
        if (self->lm_supporter[r] < 0) continue;
        int32_t cost = self->lm_supporter_cost[r] + self->relaxed_cost[r];
        for (int32_t j = self->add.start[r]; j < self->add.start[r + 1]; j++)
            if (lm_enqueue(self, self->add.data[j], cost) < 0) return -1;
    }
    while (heap->size) {
        Entry e = heap_pop(heap);
        int32_t f = e.item, prop_cost = self->fact_cost[f];
        if (prop_cost < e.cost) continue;
        for (int32_t j = self->users.start[f]; j < self->users.start[f + 1]; j++) {
            int32_t r = self->users.data[j];
            if (self->lm_supporter[r] != f) continue;
            int32_t old = self->lm_supporter_cost[r];
            if (old <= prop_cost) continue;
            /* the supporter fell: the pre-condition of maximal hmax now (the current
               one kept unless another is strictly costlier; in written order) */
            int32_t best = f;
            for (int32_t k = self->pre.start[r]; k < self->pre.start[r + 1]; k++) {
                int32_t p = self->pre.data[k];
                if (self->fact_cost[p] > self->fact_cost[best]) best = p;
            }
            self->lm_supporter[r] = best;
            self->lm_supporter_cost[r] = self->fact_cost[best];
            if (self->lm_supporter_cost[r] != old) {
                int32_t target = self->lm_supporter_cost[r] + self->relaxed_cost[r];
                for (int32_t k = self->add.start[r]; k < self->add.start[r + 1]; k++)
                    if (lm_enqueue(self, self->add.data[k], target) < 0) return -1;
            }
        }
    }
    return 0;
}

/* Whether every operator that adds f has a positive cost now: the goal zone cannot
   grow past f over zero-cost operators (f is on its border). */
static int lm_on_border(Relaxation *self, int32_t f) {
    for (int32_t j = self->achievers.start[f]; j < self->achievers.start[f + 1]; j++)
        if (self->relaxed_cost[self->achievers.data[j]] == 0) return 0;
    return 1;
}

/* The supporter a zero-cost operator r leads the goal zone to: among r's
   pre-conditions of maximal hmax, first one on the border of the goal zone, else one
   already in it, else the supporter found by the exploration (Fast Downward's
   border and goal-zone tie-breaking of the pre-condition choice function). */
static int32_t lm_zone_supporter(Relaxation *self, int32_t r) {
    int32_t sup = self->lm_supporter[r];
    if (sup < 0) return sup;
    int32_t c = self->fact_cost[sup];
    for (int32_t k = self->pre.start[r]; k < self->pre.start[r + 1]; k++) {
        int32_t p = self->pre.data[k];
        if (self->fact_cost[p] == c && lm_on_border(self, p)) return p;
    }
    for (int32_t k = self->pre.start[r]; k < self->pre.start[r + 1]; k++) {
        int32_t p = self->pre.data[k];
        if (self->fact_cost[p] == c && self->status[p] == GOAL_ZONE) return p;
    }
    return sup;
}

/* The goal zone: depth first from the goal backwards over zero-cost operators to
   their supporters (a recursion unrolled onto a stack of (fact, next achiever)). */
static void lm_goal_zone(Relaxation *self, int32_t goal) {
    int32_t *fact = self->stack, *next = self->stack + self->n_facts + 2, top = 0;
    self->status[goal] = GOAL_ZONE;
    fact[0] = goal;
    next[0] = self->achievers.start[goal];
    top = 1;
    while (top) {
        int32_t f = fact[top - 1];
        if (next[top - 1] == self->achievers.start[f + 1]) { top--; continue; }
        int32_t r = self->achievers.data[next[top - 1]++];
        if (self->relaxed_cost[r] != 0) continue;
        int32_t sup = lm_zone_supporter(self, r);
        self->lm_supporter[r] = sup;
        if (sup < 0 || self->status[sup] == GOAL_ZONE) continue;
        self->status[sup] = GOAL_ZONE;
        fact[top] = sup;
        next[top] = self->achievers.start[sup];
        top++;
    }
}

/* The cut: operators whose supporter is reached before the goal zone and which add a
   goal-zone fact.  Writes them to cut and returns their number. */
static int32_t lm_cut(Relaxation *self, int32_t *cut) {
    int32_t *stack = self->stack, top = 0, n_cut = 0, art = self->n_facts;
    /* the state's facts are sources even where the goal zone reached them (over
       zero-cost operators): they hold, so nothing needs to add them */
    for (int32_t f = 0; f <= art; f++)
        if (f == art || self->in_state[f]) {
            self->status[f] = BEFORE_GOAL_ZONE;
            stack[top++] = f;
        }
    while (top) {
        int32_t f = stack[--top];
        for (int32_t j = self->users.start[f]; j < self->users.start[f + 1]; j++) {
            int32_t r = self->users.data[j];
            if (self->lm_supporter[r] != f) continue;
            int reaches = 0;
            for (int32_t k = self->add.start[r]; k < self->add.start[r + 1]; k++)
                if (self->status[self->add.data[k]] == GOAL_ZONE) { reaches = 1; break; }
            if (reaches) { cut[n_cut++] = r; continue; }
            for (int32_t k = self->add.start[r]; k < self->add.start[r + 1]; k++) {
                int32_t e = self->add.data[k];
                if (self->status[e] != BEFORE_GOAL_ZONE) {
                    self->status[e] = BEFORE_GOAL_ZONE;
                    stack[top++] = e;
                }
            }
        }
    }
    return n_cut;
}

static PyObject *relaxation_lmcut(Relaxation *self, PyObject *state) {
    if (read_state(self, state) < 0) return NULL;
    int32_t R = self->n_relaxed + 1, F = self->n_facts + 2, goal = self->n_facts + 1;
    for (int32_t o = 0; o < self->n_ops; o++) self->owner_cost[o] = self->op_cost[o];
    self->owner_cost[self->n_ops] = 0;
    for (int32_t r = 0; r < R - 1; r++) self->relaxed_cost[r] = self->op_cost[self->owner[r]];
    self->relaxed_cost[R - 1] = 0;
    if (lm_first_exploration(self) < 0) return NULL;
    if (self->fact_cost[goal] == INF) return PyLong_FromLong(-1);
    int32_t *cut = malloc((R + 1) * sizeof(int32_t));
    int32_t *changed = malloc((R + 1) * sizeof(int32_t));
    if (!cut || !changed) { free(cut); free(changed); return PyErr_NoMemory(); }
    int64_t h = 0;
    while (self->fact_cost[goal] != 0) {
        lm_goal_zone(self, goal);
        int32_t n_cut = lm_cut(self, cut);
        if (!n_cut) break;   /* cannot happen for a reachable goal; never loop */
        int32_t m = INF;
        for (int32_t k = 0; k < n_cut; k++)
            if (self->relaxed_cost[cut[k]] < m) m = self->relaxed_cost[cut[k]];
        h += m;
        /* lower each owner once; every relaxed operator of it changes */
        int32_t n_changed = 0;
        for (int32_t k = 0; k < n_cut; k++) {
            int32_t r = cut[k];
            int32_t o = r == R - 1 ? self->n_ops : self->owner[r];
            if (self->op_mark[o] == -7) continue;
            self->op_mark[o] = -7;
            self->owner_cost[o] -= m;
            for (int32_t j = self->by_owner.start[o]; j < self->by_owner.start[o + 1]; j++) {
                int32_t s = self->by_owner.data[j];
                self->relaxed_cost[s] = self->owner_cost[o];
                changed[n_changed++] = s;
            }
        }
        for (int32_t k = 0; k < n_cut; k++) {
            int32_t r = cut[k];
            self->op_mark[r == R - 1 ? self->n_ops : self->owner[r]] = 0;
        }
        if (lm_incremental(self, changed, n_changed) < 0) { free(cut); free(changed); return NULL; }
        for (int32_t f = 0; f < F; f++)
            if (self->status[f] == GOAL_ZONE || self->status[f] == BEFORE_GOAL_ZONE)
                self->status[f] = REACHED;
    }
    free(cut);
    free(changed);
    return PyLong_FromLongLong(h);
}

static PyMethodDef relaxation_methods[] = {
    {"ff", (PyCFunction)relaxation_ff, METH_O,
     "ff(state_bytes) -> (h, preferred operators); h = -1 when unreachable"},
    {"hmax", (PyCFunction)relaxation_hmax, METH_O, "hmax(state_bytes) -> h or -1"},
    {"lmcut", (PyCFunction)relaxation_lmcut, METH_O, "lmcut(state_bytes) -> h or -1"},
    {NULL, NULL, 0, NULL}
};

static PyTypeObject RelaxationType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "oacplan.planning._native.Relaxation",
    .tp_doc = "Relaxation(n_facts, pre, add, owner, op_cost, goal)",
    .tp_basicsize = sizeof(Relaxation),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)relaxation_init,
    .tp_dealloc = (destructor)relaxation_dealloc,
    .tp_methods = relaxation_methods,
};

/* ---- successor generation ---- */

/* Operators filed under one of their pre-conditions (the trigger): a state looks only
   at the operators filed under the facts it holds, and at those without
   pre-conditions. */
typedef struct {
    PyObject_HEAD
    int32_t n_facts, n_ops;
    Rows pre;
    Rows by_trigger;        /* fact -> operators filed under it */
    int32_t *always; int32_t n_always;
    char *mark;
    int32_t *found;
} Successors;

static void successors_dealloc(Successors *self) {
    rows_free(&self->pre); rows_free(&self->by_trigger);
    free(self->always); free(self->mark); free(self->found);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static int successors_init(Successors *self, PyObject *args, PyObject *kwds) {
    int n_facts;
    PyObject *pre, *trigger;
    if (!PyArg_ParseTuple(args, "iO!O", &n_facts, &PyList_Type, &pre, &trigger)) return -1;
    Py_ssize_t n_ops = PyList_GET_SIZE(pre), n;
    self->n_facts = n_facts;
    self->n_ops = (int32_t)n_ops;
    if (read_rows(pre, n_ops, n_ops, &self->pre) < 0) return -1;
    int32_t *trig;
    if (read_ints(trigger, &trig, &n) < 0) return -1;
    if (n != n_ops) { free(trig); PyErr_SetString(PyExc_ValueError, "one trigger per operator"); return -1; }
    Rows t;
    t.start = malloc((n_ops + 1) * sizeof(int32_t));
    t.data = malloc((n_ops + 1) * sizeof(int32_t));
    self->always = malloc((n_ops + 1) * sizeof(int32_t));
    self->mark = calloc(n_facts + 1, 1);
    self->found = malloc((n_ops + 1) * sizeof(int32_t));
    if (!t.start || !t.data || !self->always || !self->mark || !self->found) {
        free(trig); PyErr_NoMemory(); return -1;
    }
    int32_t rows = 0, n_always = 0;
    for (int32_t o = 0; o < n_ops; o++) {
        t.start[o] = rows;
        if (trig[o] < 0) self->always[n_always++] = o;
        else t.data[rows++] = trig[o];
    }
    t.start[n_ops] = rows;
    self->n_always = n_always;
    /* operator -> its trigger as rows of at most one entry, transposed */
    int rc = transpose(&t, (int32_t)n_ops, n_facts, &self->by_trigger);
    rows_free(&t);
    free(trig);
    return rc;
}

static int cmp_int32(const void *a, const void *b) {
    int32_t x = *(const int32_t *)a, y = *(const int32_t *)b;
    return (x > y) - (x < y);
}

static PyObject *successors_applicable(Successors *self, PyObject *state) {
    char *buffer;
    Py_ssize_t length;
    if (PyBytes_AsStringAndSize(state, &buffer, &length) < 0) return NULL;
    const unsigned char *bits = (const unsigned char *)buffer;
    int32_t n = 0;
#define HOLDS(f) ((f) / 8 < length && (bits[(f) / 8] >> ((f) % 8) & 1))
    for (int32_t k = 0; k < self->n_always; k++) self->found[n++] = self->always[k];
    for (Py_ssize_t b = 0; b < length; b++) {
        unsigned char byte = bits[b];
        while (byte) {
            int32_t f = (int32_t)(b * 8 + __builtin_ctz(byte));
            byte &= byte - 1;
            if (f >= self->n_facts) continue;
            for (int32_t j = self->by_trigger.start[f]; j < self->by_trigger.start[f + 1]; j++) {
                int32_t o = self->by_trigger.data[j];
                int ok = 1;
                for (int32_t k = self->pre.start[o]; k < self->pre.start[o + 1]; k++)
                    if (!HOLDS(self->pre.data[k])) { ok = 0; break; }
                if (ok) self->found[n++] = o;
            }
        }
    }
#undef HOLDS
    qsort(self->found, n, sizeof(int32_t), cmp_int32);
    PyObject *out = PyList_New(n);
    if (!out) return NULL;
    for (int32_t k = 0; k < n; k++) {
        PyObject *item = PyLong_FromLong(self->found[k]);
        if (!item) { Py_DECREF(out); return NULL; }
        PyList_SET_ITEM(out, k, item);
    }
    return out;
}

static PyMethodDef successors_methods[] = {
    {"applicable", (PyCFunction)successors_applicable, METH_O,
     "applicable(state_bytes) -> the applicable operators, ascending"},
    {NULL, NULL, 0, NULL}
};

static PyTypeObject SuccessorsType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "oacplan.planning._native.Successors",
    .tp_doc = "Successors(n_facts, pre, trigger): trigger[o] is o's filing fact, -1 none",
    .tp_basicsize = sizeof(Successors),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)successors_init,
    .tp_dealloc = (destructor)successors_dealloc,
    .tp_methods = successors_methods,
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "_native",
    "Delete-relaxation heuristics (hFF, hmax, LM-cut) in C.", -1, NULL
};

PyMODINIT_FUNC PyInit__native(void) {
    if (PyType_Ready(&RelaxationType) < 0 || PyType_Ready(&SuccessorsType) < 0) return NULL;
    PyObject *m = PyModule_Create(&module);
    if (!m) return NULL;
    Py_INCREF(&RelaxationType);
    Py_INCREF(&SuccessorsType);
    if (PyModule_AddObject(m, "Relaxation", (PyObject *)&RelaxationType) < 0 ||
        PyModule_AddObject(m, "Successors", (PyObject *)&SuccessorsType) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
