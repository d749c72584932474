/*
 * Live curves: what the page draws for a rate slider's position, with no request to the server.
 *
 * The server sends, with every whole figure it draws, a live model (components/full_car/live.py): the
 * full car's matrices as affine functions of the modal rates, the checks a design must pass,
 * and a recipe per figure. From the rates in the sliders this file does what the library
 * does for a design (vehicle_model: rate_terms, stability_of, resonance_grid,
 * SecondOrderSystem.frequency_response; components/page/figures.py: _channel_values, y_ranges):
 * the current design's curves and y ranges, and the Dash patches that put them on the figures.
 * Whatever it cannot decide as the server would (a design that fails a check, is not clearly
 * stable, or would change a legend or title) is a problem, which the server draws instead
 * (update_plots). When and where the page draws is assets/live_drawing.js.
 * tests/test_live_curves.py checks every step against numpy and the library.
 *
 * Every number this file decides by (the grid's peak offsets and damping floor, the round-off
 * mask, the dB floor, the range margin, the stability and definiteness margins) comes with the
 * model, `model.rules` and `model.grid` (components/full_car/live.py RULES): none is written here.
 */
(function () {
    'use strict';

    // --- small dense linear algebra ------------------------------------------------------

    /* Solve A X = B in place for complex A (n x n) and B (n x m), row-major re/im arrays,
       by Gaussian elimination with partial pivoting; X overwrites B. */
    function solveComplex(n, m, aRe, aIm, bRe, bIm) {
        for (var k = 0; k < n; k++) {
            var pivot = k, best = -1;
            for (var i = k; i < n; i++) {
                var size = Math.abs(aRe[i * n + k]) + Math.abs(aIm[i * n + k]);
                if (size > best) { best = size; pivot = i; }
            }
            if (!(best > 0)) { throw new Error('singular dynamic stiffness'); }
            if (pivot !== k) {
                swapRows(aRe, n, k, pivot); swapRows(aIm, n, k, pivot);
                swapRows(bRe, m, k, pivot); swapRows(bIm, m, k, pivot);
            }
            var pr = aRe[k * n + k], pi = aIm[k * n + k], norm = pr * pr + pi * pi;
            var invRe = pr / norm, invIm = -pi / norm;
            for (var r = k + 1; r < n; r++) {
                var xr = aRe[r * n + k], xi = aIm[r * n + k];
                if (xr === 0 && xi === 0) { continue; }
                var fr = xr * invRe - xi * invIm, fi = xr * invIm + xi * invRe;
                for (var c = k; c < n; c++) {
                    var ur = aRe[k * n + c], ui = aIm[k * n + c];
                    aRe[r * n + c] -= fr * ur - fi * ui;
                    aIm[r * n + c] -= fr * ui + fi * ur;
                }
                for (var j = 0; j < m; j++) {
                    var vr = bRe[k * m + j], vi = bIm[k * m + j];
                    bRe[r * m + j] -= fr * vr - fi * vi;
                    bIm[r * m + j] -= fr * vi + fi * vr;
                }
            }
        }
        for (var row = n - 1; row >= 0; row--) {
            var dr = aRe[row * n + row], di = aIm[row * n + row], dn = dr * dr + di * di;
            for (var col = 0; col < m; col++) {
                var sr = bRe[row * m + col], si = bIm[row * m + col];
                for (var q = row + 1; q < n; q++) {
                    var ar = aRe[row * n + q], ai = aIm[row * n + q];
                    var yr = bRe[q * m + col], yi = bIm[q * m + col];
                    sr -= ar * yr - ai * yi;
                    si -= ar * yi + ai * yr;
                }
                bRe[row * m + col] = (sr * dr + si * di) / dn;
                bIm[row * m + col] = (si * dr - sr * di) / dn;
            }
        }
    }

    function swapRows(a, width, i, j) {
        for (var c = 0; c < width; c++) {
            var t = a[i * width + c]; a[i * width + c] = a[j * width + c]; a[j * width + c] = t;
        }
    }

    // --- eigenvalues (the page needs no eigenvectors: the stability check and the grid) -------
    //
    // Provenance: written for this page from JAMA's EigenvalueDecomposition (orthes and the
    // eigenvalue part of hqr2), by The MathWorks and NIST, which is in the public domain; JAMA
    // derives them from EISPACK's orthes and hqr2 (Martin and Wilkinson, Handbook for Automatic
    // Computation, vol. II, 1971). As EISPACK's hqr does when no Schur vectors are wanted, each QR
    // step here updates the active block alone. The balancing is Parlett and Reinsch's scaling
    // (Numer. Math. 13, 1969: EISPACK balanc, LAPACK dgebal), which JAMA lacks and the full car
    // needs (its stiffness-over-mass entries are 1e4 times its unit ones: docs/eigenvalues.md),
    // written here from that description. Licence: JAMA is in the public domain; this rewrite is
    // under the project's licence.

    /* Eigenvalues of a real n x n matrix (array of rows), as {re, im} arrays (a complex pair
       with the positive imaginary part first): balanced, reduced to Hessenberg form by
       Householder similarities, then the Francis double-shift QR algorithm. Throws if the QR
       iteration has not converged after 30 n steps (EISPACK hqr's limit). */
    function eigenvalues(matrix) {
        var h = matrix.map(function (row) { return Float64Array.from(row); });
        balance(h);
        reduceToHessenberg(h);
        return hessenbergEigenvalues(h);
    }

    /* Scale row i by 1 / f and column i by f (a similarity, so the eigenvalues stay), f a power
       of two (so no digit is lost), until each row's and column's off-diagonal 1-norms are
       within a factor of about 2 of each other: the QR algorithm's error is proportional to the
       norm of the matrix it works on, which this makes nearly the smallest of its kind. */
    function balance(h) {
        var n = h.length, scaled = true, i, j;
        while (scaled) {
            scaled = false;
            for (i = 0; i < n; i++) {
                var column = 0, row = 0;
                for (j = 0; j < n; j++) {
                    if (j !== i) { column += Math.abs(h[j][i]); row += Math.abs(h[i][j]); }
                }
                if (column === 0 || row === 0) { continue; }
                // The power of two nearest sqrt(row / column) makes column * f and row / f equal.
                var f = Math.pow(2, Math.round(0.5 * Math.log2(row / column)));
                // Only a clear gain (5 %) counts, which ends the sweeps.
                if (column * f + row / f < 0.95 * (column + row)) {
                    for (j = 0; j < n; j++) { h[i][j] /= f; h[j][i] *= f; }
                    scaled = true;
                }
            }
        }
    }

    /* Upper Hessenberg form of h in place (zero below the first subdiagonal), by one
       Householder similarity per column (JAMA's orthes, its transformations not kept). */
    function reduceToHessenberg(h) {
        var n = h.length, v = new Float64Array(n), i, j, k;
        for (k = 1; k < n - 1; k++) {
            // The reflection I - v v' / beta that takes column k - 1 below row k - 1 to a multiple
            // of its first element; the column scaled by its 1-norm first, against overflow.
            var scale = 0, squares = 0;
            for (i = k; i < n; i++) { scale += Math.abs(h[i][k - 1]); }
            if (scale === 0) { continue; }
            for (i = k; i < n; i++) { v[i] = h[i][k - 1] / scale; squares += v[i] * v[i]; }
            var alpha = v[k] > 0 ? -Math.sqrt(squares) : Math.sqrt(squares); // no cancellation in v[k]
            var beta = squares - v[k] * alpha;
            v[k] -= alpha;
            for (j = k; j < n; j++) { // from the left (column k - 1 is set below)
                var left = 0;
                for (i = k; i < n; i++) { left += v[i] * h[i][j]; }
                left /= beta;
                for (i = k; i < n; i++) { h[i][j] -= left * v[i]; }
            }
            for (i = 0; i < n; i++) { // from the right
                var right = 0;
                for (j = k; j < n; j++) { right += h[i][j] * v[j]; }
                right /= beta;
                for (j = k; j < n; j++) { h[i][j] -= right * v[j]; }
            }
            h[k][k - 1] = scale * alpha;
            for (i = k + 1; i < n; i++) { h[i][k - 1] = 0; }
        }
    }

    var EPSILON = Math.pow(2, -52);

    /* The eigenvalues of the upper Hessenberg matrix h (overwritten), by Francis double-shift QR
       steps on its trailing unreduced block, splitting off a 1x1 or 2x2 block whenever a
       subdiagonal element becomes negligible (JAMA's hqr2, eigenvalues only). */
    function hessenbergEigenvalues(h) {
        var n = h.length, re = new Array(n).fill(0), im = new Array(n).fill(0);
        var norm = 0, shifted = 0, steps = 0, stepsOfBlock = 0, last = n - 1, i, j;
        for (i = 0; i < n; i++) { for (j = Math.max(i - 1, 0); j < n; j++) { norm += Math.abs(h[i][j]); } }
        while (last >= 0) {
            var first = blockStart(h, last, norm);
            if (first === last) { // a 1x1 block: a real eigenvalue
                re[last] = h[last][last] + shifted;
                last -= 1;
                stepsOfBlock = 0;
            } else if (first === last - 1) { // a 2x2 block: a real or a complex pair
                pairOfBlock(h, last, shifted, re, im);
                last -= 2;
                stepsOfBlock = 0;
            } else {
                if (++steps > 30 * n) { throw new Error('eigenvalues: no convergence'); }
                shifted += francisStep(h, first, last, stepsOfBlock++);
            }
        }
        return {re: re, im: im};
    }

    /* The first row of the unreduced block that ends at row `last`: where the subdiagonal is
       negligible beside its two diagonal neighbours (or the whole matrix, if they are zero). */
    function blockStart(h, last, norm) {
        for (var first = last; first > 0; first--) {
            var s = Math.abs(h[first - 1][first - 1]) + Math.abs(h[first][first]);
            if (Math.abs(h[first][first - 1]) <= EPSILON * (s === 0 ? norm : s)) { break; }
        }
        return first;
    }

    /* The eigenvalues of the 2x2 block of h ending at row `last`, plus `shifted`, into re and im:
       its characteristic equation solved without cancellation. */
    function pairOfBlock(h, last, shifted, re, im) {
        var w = h[last][last - 1] * h[last - 1][last];
        var p = (h[last - 1][last - 1] - h[last][last]) / 2, q = p * p + w, z = Math.sqrt(Math.abs(q));
        var x = h[last][last] + shifted;
        if (q >= 0) {
            z = p >= 0 ? p + z : p - z;
            re[last - 1] = x + z;
            re[last] = z !== 0 ? x - w / z : x + z;
        } else {
            re[last - 1] = re[last] = x + p;
            im[last - 1] = z;
            im[last] = -z;
        }
    }

    /* One Francis double-shift QR step on rows and columns first..last of h (first < last - 1),
       shifted by the trailing 2x2 block's eigenvalues, or by an exceptional shift after 10 and 30
       steps without a split (Wilkinson's; MATLAB's, as in JAMA). Returns the shift it subtracted
       from the whole leading diagonal 0..last, which the eigenvalues found later get back. */
    function francisStep(h, first, last, stepsOfBlock) {
        var x = h[last][last], y = h[last - 1][last - 1], w = h[last][last - 1] * h[last - 1][last];
        var subtracted = 0, s, i;
        if (stepsOfBlock === 10) {
            subtracted = x;
            s = Math.abs(h[last][last - 1]) + Math.abs(h[last - 1][last - 2]);
            x = y = 0.75 * s;
            w = -0.4375 * s * s;
        } else if (stepsOfBlock === 30) {
            s = (y - x) / 2;
            s = s * s + w;
            if (s > 0) {
                s = y < x ? -Math.sqrt(s) : Math.sqrt(s);
                subtracted = x - w / ((y - x) / 2 + s);
                x = y = w = 0.964;
            }
        }
        for (i = 0; i <= last && subtracted !== 0; i++) { h[i][i] -= subtracted; }
        var top = doubleShiftStart(h, first, last, x, y, w);
        for (i = top.row + 2; i <= last; i++) { // the bulge's room below the subdiagonal
            h[i][i - 2] = 0;
            if (i > top.row + 2) { h[i][i - 3] = 0; }
        }
        chaseBulge(h, first, last, top);
        return subtracted;
    }

    /* Where the double step starts: the highest row m >= first at which two consecutive small
       subdiagonal elements let it begin, with the first column of (H - s1)(H - s2) there,
       normalised, as {row, p, q, r}; x + y is the shifts' sum, x y - w their product. */
    function doubleShiftStart(h, first, last, x, y, w) {
        for (var m = last - 2; ; m--) {
            var z = h[m][m], r = x - z, s = y - z;
            var p = (r * s - w) / h[m + 1][m] + h[m][m + 1], q = h[m + 1][m + 1] - z - r - s;
            r = h[m + 2][m + 1];
            s = Math.abs(p) + Math.abs(q) + Math.abs(r);
            p /= s; q /= s; r /= s;
            if (m === first) { return {row: m, p: p, q: q, r: r}; }
            var coupling = Math.abs(h[m][m - 1]) * (Math.abs(q) + Math.abs(r));
            var size = Math.abs(p) * (Math.abs(h[m - 1][m - 1]) + Math.abs(z) + Math.abs(h[m + 1][m + 1]));
            if (coupling < EPSILON * size) { return {row: m, p: p, q: q, r: r}; }
        }
    }

    /* The double step's 3x3 Householder reflections from row top.row down to last, each chasing
       the bulge one row down; only the active block (rows and columns first..last) is updated,
       which leaves its eigenvalues right (the rest would matter for Schur vectors alone). */
    function chaseBulge(h, first, last, top) {
        var m = top.row, p = top.p, q = top.q, r = top.r, x = 1, i, j, k;
        for (k = m; k < last; k++) {
            var notLast = k !== last - 1;
            if (k !== m) {
                p = h[k][k - 1];
                q = h[k + 1][k - 1];
                r = notLast ? h[k + 2][k - 1] : 0;
                x = Math.abs(p) + Math.abs(q) + Math.abs(r);
                if (x === 0) { continue; }
                p /= x; q /= x; r /= x;
            }
            var s = Math.sqrt(p * p + q * q + r * r);
            if (p < 0) { s = -s; }
            if (s === 0) { continue; }
            if (k !== m) {
                h[k][k - 1] = -s * x;
            } else if (first !== m) {
                h[k][k - 1] = -h[k][k - 1];
            }
            p += s;
            var u = p / s, v = q / s, t = r / s;
            q /= p;
            r /= p;
            for (j = k; j <= last; j++) { // rows k, k + 1, k + 2
                p = h[k][j] + q * h[k + 1][j];
                if (notLast) { p += r * h[k + 2][j]; h[k + 2][j] -= p * t; }
                h[k][j] -= p * u;
                h[k + 1][j] -= p * v;
            }
            for (i = first; i <= Math.min(last, k + 3); i++) { // columns k, k + 1, k + 2
                p = u * h[i][k] + v * h[i][k + 1];
                if (notLast) { p += t * h[i][k + 2]; h[i][k + 2] -= p * r; }
                h[i][k] -= p;
                h[i][k + 1] -= p * q;
            }
        }
    }

    // --- the full car of a design ---------------------------------------------------------

    /* Mass, damping and stiffness (arrays of rows) of the design with `rates` (name -> value). */
    function systemMatrices(system, rates) {
        var stiffness = system.stiffness.map(function (row) { return row.slice(); });
        var damping = system.damping.map(function (row) { return row.slice(); });
        Object.keys(system.terms).forEach(function (name) {
            var value = rates[name], term = system.terms[name];
            [['stiffness', stiffness], ['damping', damping]].forEach(function (pair) {
                var matrix = term[pair[0]];
                if (!matrix || value === 0) { return; }
                for (var i = 0; i < matrix.length; i++) {
                    for (var j = 0; j < matrix.length; j++) { pair[1][i][j] += value * matrix[i][j]; }
                }
            });
        });
        return {mass: system.mass, damping: damping, stiffness: stiffness};
    }

    /* The state matrix A of x = (q, q'): [[0, I], [-M^-1 K, -M^-1 C]]. */
    function stateMatrix(matrices) {
        var n = matrices.mass.length, a = [], i, j;
        var massInvK = solveRealRows(matrices.mass, matrices.stiffness);
        var massInvC = solveRealRows(matrices.mass, matrices.damping);
        for (i = 0; i < 2 * n; i++) { a.push(new Array(2 * n).fill(0)); }
        for (i = 0; i < n; i++) {
            a[i][n + i] = 1;
            for (j = 0; j < n; j++) { a[n + i][j] = -massInvK[i][j]; a[n + i][n + j] = -massInvC[i][j]; }
        }
        return a;
    }

    function solveRealRows(a, b) { // M^-1 B for real M (arrays of rows)
        var n = a.length, m = b[0].length;
        var aRe = Float64Array.from([].concat.apply([], a)), aIm = new Float64Array(n * n);
        var bRe = Float64Array.from([].concat.apply([], b)), bIm = new Float64Array(n * m);
        solveComplex(n, m, aRe, aIm, bRe, bIm);
        var rows = [];
        for (var i = 0; i < n; i++) { rows.push(Array.from(bRe.subarray(i * m, (i + 1) * m))); }
        return rows;
    }

    /* vehicle_model.stability_of, with the page's stricter bound for "stable" (full_car/live.py
       PAGE_STABILITY_MARGIN). */
    function isClearlyStable(eig, rules) {
        var largest = rules.eigenvalue_scale_floor_per_s;
        for (var i = 0; i < eig.re.length; i++) { largest = Math.max(largest, Math.hypot(eig.re[i], eig.im[i])); }
        return eig.re.every(function (re) { return re < -rules.stability_margin * largest; });
    }

    function geomspace(low, high, count) {
        var out = new Array(count), a = Math.log10(low), b = Math.log10(high);
        for (var k = 0; k < count; k++) { out[k] = Math.pow(10, a + (b - a) * k / (count - 1)); }
        out[0] = low;
        out[count - 1] = high;
        return out;
    }

    /* vehicle_model.resonance_grid over the peaks of the eigenvalues (one per complex pair),
       each peak's points as vehicle_model.peak_points places them. */
    function resonanceGrid(grid, rules, eig) {
        var points = geomspace(grid.f_min_hz, grid.f_max_hz, grid.n_base);
        var offsets = grid.peak_offsets, count = offsets.length, k;
        for (var i = 0; i < eig.re.length; i++) {
            if (!(eig.im[i] > 0)) { continue; }
            var omega = Math.hypot(eig.re[i], eig.im[i]);
            var naturalHz = omega / (2 * Math.PI), ratio = -eig.re[i] / omega;
            if (!(isFinite(naturalHz) && naturalHz > 0) || !isFinite(ratio) || ratio >= 1) { continue; }
            var zeta = Math.max(ratio, rules.peak_damping_floor);
            var peakHz = naturalHz * Math.sqrt(Math.max(1 - 2 * zeta * zeta, 0)) || naturalHz;
            for (k = 0; k < count; k++) { points.push(peakHz * (1 + offsets[k] * zeta)); }
        }
        points = points.filter(function (f) { return f >= grid.f_min_hz && f <= grid.f_max_hz; });
        points.sort(function (p, q) { return p - q; });
        return points.filter(function (f, index) { return index === 0 || f !== points[index - 1]; });
    }

    /* SecondOrderSystem.frequency_response: H[f][out][in] as {re, im} Float64Arrays, flat. */
    function frequencyResponse(system, matrices, freqHz) {
        var n = matrices.mass.length, nIn = system.input[0].length, nOut = system.output_displacement.length;
        var re = new Float64Array(freqHz.length * nOut * nIn), im = new Float64Array(re.length);
        var aRe = new Float64Array(n * n), aIm = new Float64Array(n * n);
        var xRe = new Float64Array(n * nIn), xIm = new Float64Array(n * nIn);
        var cq = system.output_displacement, cv = system.output_velocity, ca = system.output_acceleration;
        var du = system.output_feedthrough, i, j, o;
        for (var f = 0; f < freqHz.length; f++) {
            var w = 2 * Math.PI * freqHz[f], w2 = w * w;
            for (i = 0; i < n; i++) {
                for (j = 0; j < n; j++) {
                    aRe[i * n + j] = matrices.stiffness[i][j] - w2 * matrices.mass[i][j];
                    aIm[i * n + j] = w * matrices.damping[i][j];
                }
                for (j = 0; j < nIn; j++) { xRe[i * nIn + j] = system.input[i][j]; xIm[i * nIn + j] = 0; }
            }
            solveComplex(n, nIn, aRe, aIm, xRe, xIm);
            for (o = 0; o < nOut; o++) {
                for (j = 0; j < nIn; j++) {
                    var sr = du[o][j], si = 0;
                    for (i = 0; i < n; i++) {
                        var mr = cq[o][i] - w2 * ca[o][i], mi = w * cv[o][i];
                        sr += mr * xRe[i * nIn + j] - mi * xIm[i * nIn + j];
                        si += mr * xIm[i * nIn + j] + mi * xRe[i * nIn + j];
                    }
                    var at = (f * nOut + o) * nIn + j;
                    re[at] = sr;
                    im[at] = si;
                }
            }
        }
        return {re: re, im: im, nOut: nOut, nIn: nIn, freqHz: freqHz};
    }

    // --- what the figures show ------------------------------------------------------------

    function unwrap(phases) { // numpy.unwrap with the default period 2 pi
        var out = phases.slice(), correction = 0, twoPi = 2 * Math.PI;
        for (var k = 1; k < phases.length; k++) {
            var dd = phases[k] - phases[k - 1];
            var ddmod = ((dd + Math.PI) % twoPi + twoPi) % twoPi - Math.PI;
            if (ddmod === -Math.PI && dd > 0) { ddmod = Math.PI; }
            if (Math.abs(dd) >= Math.PI) { correction += ddmod - dd; }
            out[k] = phases[k] + correction;
        }
        return out;
    }

    /* figures._channel_values and Curves.negligible for one trace: y per frequency, NaN where
       the channel is round-off beside its output's largest response at that frequency. */
    function traceValues(response, trace, scale, rules) {
        var nF = response.freqHz.length, nIn = response.nIn, nOut = response.nOut;
        var values = new Array(nF), negligible = new Array(nF), angles = new Array(nF);
        for (var f = 0; f < nF; f++) {
            var base = (f * nOut + trace.output) * nIn, largest = 0;
            for (var j = 0; j < nIn; j++) {
                largest = Math.max(largest, Math.hypot(response.re[base + j], response.im[base + j]));
            }
            var re = response.re[base + trace.input], im = response.im[base + trace.input];
            var magnitude = Math.hypot(re, im);
            negligible[f] = magnitude <= rules.round_off * largest;
            angles[f] = Math.atan2(im, re);
            var shown = magnitude / Math.abs(trace.divisor);
            values[f] = scale === 'db' ? 20 * Math.log10(Math.max(shown, rules.magnitude_floor)) : shown;
        }
        if (trace.quantity === 'phase') {
            values = unwrap(angles).map(function (radians) { return radians * 180 / Math.PI; });
        }
        return {
            y: values.map(function (value, k) { return negligible[k] ? NaN : value; }),
            exactZero: negligible.every(Boolean),
        };
    }

    function snappedRange(low, high, step, rules) { // figures._snapped_range
        var margin = rules.range_margin * Math.max(high - low, step);
        return [step * Math.floor((low - margin) / step), step * Math.ceil((high + margin) / step)];
    }

    /* figures.y_ranges: the current design's finite values merged with the other designs'. */
    function yRanges(recipe, ys, rules) {
        var ranges = {};
        Object.keys(recipe.axes).forEach(function (axis) {
            var spec = recipe.axes[axis], low = Infinity, high = -Infinity;
            if (spec.others) { low = spec.others[0]; high = spec.others[1]; }
            recipe.traces.forEach(function (trace, index) {
                if (trace.axis !== axis) { return; }
                ys[index].forEach(function (y) {
                    if (spec.log) { if (!(y > 0)) { return; } y = Math.log10(y); }
                    if (isFinite(y)) { low = Math.min(low, y); high = Math.max(high, y); }
                });
            });
            if (low <= high) { ranges[axis] = snappedRange(low, high, spec.step, rules); }
        });
        return ranges;
    }

    // --- checks a design must pass (vehicle_model.ModalRates) -----------------------------

    /* Why the page cannot draw these rates itself, or null: a value out of its range, or a
       block of the stiffness not clearly positive definite or of the damping not clearly
       positive semi-definite (the server then says what is wrong). */
    function rateProblem(model, rates) {
        var checks = model.rate_checks, names = Object.keys(checks), rules = model.rules;
        for (var k = 0; k < names.length; k++) {
            var name = names[k], value = rates[name], check = checks[name];
            if (typeof value !== 'number' || !isFinite(value)) { return name + ' is not a number'; }
            var below = check.low !== null && (check.low_inclusive ? value < check.low : value <= check.low);
            if (below || (check.high !== null && value > check.high)) { return name + ' is out of range'; }
        }
        var kinds = Object.keys(model.coupled_blocks);
        for (var b = 0; b < kinds.length; b++) {
            var blocks = model.coupled_blocks[kinds[b]], semi = kinds[b] === 'damping';
            // validation.check_definite measures the smallest eigenvalue against the largest
            // diagonal rate of the whole matrix: so does this, with a margin, and also against
            // the block's own rates (full_car/live.py PAGE_DEFINITE_MARGIN_OF_BLOCK, _OF_MATRIX).
            var scale = 0;
            blocks.forEach(function (block) {
                scale = Math.max(scale, Math.abs(rates[block[0]]), Math.abs(rates[block[1]]));
            });
            for (var i = 0; i < blocks.length; i++) {
                var p = rates[blocks[i][0]], q = rates[blocks[i][1]], c = rates[blocks[i][2]];
                if (semi && c === 0) { continue; } // the diagonal rates are >= 0 (checked above)
                var smallest = (p + q) / 2 - Math.hypot((p - q) / 2, c);
                var ofBlock = rules.definite_margin_of_block * Math.max(Math.abs(p), Math.abs(q));
                if (!(smallest > ofBlock && smallest > rules.definite_margin_of_matrix * scale)) {
                    return blocks[i][2] + ' is at or beyond the limit of its block';
                }
            }
        }
        return null;
    }

    // --- the curves of a design, and the patches that put them on Dash's figures ------------

    /* The current design's curves for `rates` in each figure of `model`: the frequencies, each
       current trace's y (by its meta) and the y ranges; or {problem} when the server must draw it. */
    function designCurves(model, rates) {
        var problem = rateProblem(model, rates);
        if (problem) { return {problem: problem}; }
        try {
            return curvesOf(model, rates);
        } catch (error) { // a singular solve or an eigenvalue search that did not converge
            return {problem: String(error.message || error)};
        }
    }

    function curvesOf(model, rates) {
        var matrices = systemMatrices(model.system, rates);
        var eig = eigenvalues(stateMatrix(matrices));
        if (!isClearlyStable(eig, model.rules)) { return {problem: 'not clearly stable'}; }
        var freqHz = resonanceGrid(model.grid, model.rules, eig);
        var response = frequencyResponse(model.system, matrices, freqHz);
        var figures = {}, groups = Object.keys(model.figures);
        for (var g = 0; g < groups.length; g++) {
            var recipe = model.figures[groups[g]], traces = [];
            for (var t = 0; t < recipe.traces.length; t++) {
                var trace = recipe.traces[t], shown = traceValues(response, trace, model.scale, model.rules);
                if (shown.exactZero !== trace.exact_zero) {
                    return {problem: 'a channel turns exactly zero or no longer is'};
                }
                traces.push({meta: trace.meta, y: shown.y});
            }
            var ys = traces.map(function (curve) { return curve.y; });
            figures[groups[g]] = {traces: traces, ranges: yRanges(recipe, ys, model.rules)};
        }
        return {freqHz: freqHz, figures: figures};
    }

    /* Which curves a figure shows, as its layout.datarevision: the live model's figures (their
       key, the vehicle) and the rates. The server's whole figures have none. While it stays the
       same, Plotly.react compares no data array: handing Dash curves already on screen redraws
       nothing. */
    function curvesKey(model, rates) {
        var names = Object.keys(model.design.modal_rates);
        var values = names.map(function (name) { return rates[name]; });
        return JSON.stringify([model.figures_key, model.design.vehicle, values]);
    }

    var ARRAY_KEYS = ['x', 'y'];

    /* A trace's array as a plain Array of the same numbers: Plotly.react takes a typed array
       (as the server's base64 float64 arrays decode, figures.wire_figure) as changed at every
       call, and redraws its figure whole. */
    function plainArray(values) {
        if (Array.isArray(values)) { return values; }
        if (ArrayBuffer.isView(values)) { return Array.from(values); }
        if (values && typeof values.bdata === 'string') {
            if (values.dtype !== 'f8') { throw new Error('live curves: a typed array of dtype ' + values.dtype); }
            var text = atob(values.bdata), bytes = new DataView(new ArrayBuffer(text.length)), out = [];
            for (var i = 0; i < text.length; i++) { bytes.setUint8(i, text.charCodeAt(i)); }
            for (var k = 0; k < text.length / 8; k++) { out.push(bytes.getFloat64(8 * k, true)); }
            return out;
        }
        return values;
    }

    /* `trace` with its arrays plain (plainArray). */
    function plainTrace(trace) {
        var copy = Object.assign({}, trace);
        ARRAY_KEYS.forEach(function (name) {
            if (copy[name] !== undefined && copy[name] !== null) { copy[name] = plainArray(copy[name]); }
        });
        return copy;
    }

    /* Where each trace of `figure` sits in it, by meta (figures.trace_meta). */
    function traceIndices(figure) {
        var at = {};
        ((figure && figure.data) || []).forEach(function (trace, index) {
            if (trace.meta) { at[trace.meta] = index; }
        });
        return at;
    }

    /* Dash patches of the figures Dash holds (`held`: group -> figure) that put `curves` on them
       under `key`: each current trace's x and y (found by its meta), the y ranges, the key, and
       every other trace's arrays that Dash holds encoded, as plain arrays of the same numbers
       (so that dcc.Graph's Plotly.react of the patched figure finds nothing to redraw).
       {patches: group -> patch} or {problem}. */
    function patchesFor(model, curves, key, held) {
        var patches = {}, groups = Object.keys(model.figures);
        for (var g = 0; g < groups.length; g++) {
            var group = groups[g], figure = held[group], drawn = curves.figures[group];
            var at = traceIndices(figure), current = {}, patch = new window.dash_clientside.Patch();
            for (var t = 0; t < drawn.traces.length; t++) {
                var meta = drawn.traces[t].meta;
                if (!(meta in at)) { return {problem: 'no trace ' + meta + ' is shown'}; }
                current[at[meta]] = true;
                patch.assign(['data', at[meta], 'x'], curves.freqHz.slice());
                patch.assign(['data', at[meta], 'y'], drawn.traces[t].y.slice());
            }
            figure.data.forEach(function (trace, index) {
                ARRAY_KEYS.forEach(function (name) {
                    var values = trace[name];
                    if (!current[index] && values && !Array.isArray(values)) {
                        patch.assign(['data', index, name], plainArray(values));
                    }
                });
            });
            Object.keys(drawn.ranges).forEach(function (axis) {
                patch.assign(['layout', axis, 'range'], drawn.ranges[axis]);
            });
            patch.assign(['layout', 'datarevision'], key);
            patches[group] = patch.build();
        }
        return {patches: patches};
    }

    // The pieces assets/live_drawing.js draws with, and tests/test_live_curves.py checks against
    // numpy and the library.
    window.rideLab = Object.assign(window.rideLab || {}, {
        solveComplex: solveComplex,
        eigenvalues: eigenvalues,
        systemMatrices: systemMatrices,
        stateMatrix: stateMatrix,
        resonanceGrid: resonanceGrid,
        frequencyResponse: frequencyResponse,
        unwrap: unwrap,
        rateProblem: rateProblem,
        designCurves: designCurves,
        curvesKey: curvesKey,
        plainArray: plainArray,
        plainTrace: plainTrace,
        traceIndices: traceIndices,
        patchesFor: patchesFor,
    });
}());
