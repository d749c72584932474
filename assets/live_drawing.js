/*
 * Live drawing: when and where the page draws a rate slider's move (assets/live_curves.js says
 * what it draws), at the display's rate, outside Dash.
 *
 * A rate slider gives Dash its value only when a move ends (controls.PAGE_DRAWN_KINDS: the
 * pointer up, each key press). While it moves, this file watches its handle (aria-valuenow),
 * draws the curves of the rates the handles show straight into the Plotly figures on screen,
 * at most once per animation frame (Plotly.animate: the traces, no full redraw; the y ranges
 * as drawn), and, once the sliders rest (`hand_over_quiet_ms`) and Dash holds their values,
 * hands what it drew to Dash (the page-drawn store). The page's callback then writes the same
 * curves and their y ranges into the figures Dash holds, under the key (layout.datarevision)
 * the figures on screen already have, so dcc.Graph's Plotly.react of them redraws nothing but
 * a y range that moved; and the design store and the status line. What the page cannot draw as
 * the server would it leaves as drawn, and the callback hands it to the server once the
 * sliders rest.
 *
 * Whatever reaches Dash is what the screen shows: exports, the link, the read-outs and later
 * redraws start from it. docs/data-flow.md has the stores and the hand-over rules.
 */
(function () {
    'use strict';

    var lab = function () { return window.rideLab; }; // assets/live_curves.js, loaded before this

    // --- what the page reads: the ids the page's callback arms it with, and Dash's store ---

    /* The ids this file reads between the callback's calls, and its rules (live.PAGE_DRAWING:
       the quiet pause, the animation): set by the callback's first call. */
    var page = null, rules = null;

    function arm(ids, drawing) {
        var stringify = window.dash_component_api.stringifyId;
        page = Object.assign({}, ids, {rateElements: new Set(ids.rateIds.map(stringify))});
        rules = drawing;
    }

    function held(id) { // a component's props as Dash holds them now
        var node = window.dash_component_api.getLayout(id);
        return (node && node.props) || {};
    }

    function named(ids, values) {
        var out = {};
        ids.forEach(function (id, k) { out[id.name] = values[k]; });
        return out;
    }

    function sameValues(a, b) {
        return Object.keys(b).every(function (name) { return a[name] === b[name]; });
    }

    function sliderHandle(id) {
        var root = document.getElementById(window.dash_component_api.stringifyId(id));
        return root && root.querySelector('[role=slider]');
    }

    /* What the page shows now: the live model, the vehicle and the key of the whole figures as
       Dash holds them, the rates as the sliders' handles show them (Dash's value for a slider
       not in the page), and whether Dash holds those rates too (a drag not yet let go: no). */
    function shownState() {
        var rates = {}, committed = true;
        page.rateIds.forEach(function (id) {
            var value = held(id).value, handle = sliderHandle(id);
            var shown = handle ? Number(handle.getAttribute('aria-valuenow')) : value;
            rates[id.name] = shown;
            committed = committed && shown === value;
        });
        return {
            model: held(page.liveModel).data,
            vehicle: named(page.vehicleIds, page.vehicleIds.map(function (id) { return held(id).value; })),
            drawnKey: held(page.drawnFigures).data,
            rates: rates,
            committed: committed,
        };
    }

    // --- what to draw ---------------------------------------------------------------------

    /* The figure on screen of graph `id`, once Plotly has drawn it; null for a hidden tab's
       (dcc.Tabs mounts the open tab's graphs alone). */
    function plotted(id) {
        var root = document.getElementById(window.dash_component_api.stringifyId(id));
        var gd = root && root.querySelector('.js-plotly-plot');
        return gd && gd._fullLayout && gd.data ? gd : null;
    }

    /* Whether Dash holds the server's own figures (no key: whole figures), and the screen shows
       them or is about to (dcc.Graph draws what Dash holds), not the page's drawing over them. */
    function showsServerFigures(model) {
        return Object.keys(model.figures).every(function (group) {
            var id = model.figures[group].graph_id, figure = held(id).figure, gd = plotted(id);
            var drawnOver = gd && gd.data !== figure.data && copiedFrom.get(gd) === figure.data;
            return figure && !figure.layout.datarevision && !drawnOver;
        });
    }

    /* Why the live model cannot draw `state`'s figures at all, or null (hand-over rules 1-3,
       docs/data-flow.md). */
    function modelProblem(state) {
        var model = state.model;
        if (!model) { return 'no live model of the figures shown'; }
        // The server keeps the figures when it cannot draw, and the renderer drops an answer
        // that a newer request overtakes: a model of a vehicle move alone may describe other
        // figures than those shown (whose key comes with them).
        if (!model.figures_drawn && model.figures_key !== state.drawnKey) {
            return 'the figures shown were drawn for another view, baseline or overlays';
        }
        if (!sameValues(state.vehicle, model.design.vehicle)) { return 'the vehicle changed'; }
        return null;
    }

    /* What the page makes of `state`'s rates (the hand-over rules): {handOver: reason} when only
       the server can draw them; {shown: true} when Dash holds the server's figures of these
       rates (rule 5), or, `drawn`, the page's, on screen too; `drawn`, {onScreen: true} when
       the screen shows them but Dash does not hold them yet; otherwise {curves, key} (rule 6). */
    function decide(state, drawn) {
        var problem = modelProblem(state), model = state.model;
        if (problem) { return {handOver: problem}; }
        if (model.figures_drawn && sameValues(state.rates, model.design.modal_rates) && showsServerFigures(model)) {
            return {shown: true};
        }
        var key = lab().curvesKey(model, state.rates);
        if (drawn && holdsKey(model, key)) { return {shown: true}; }
        if (drawn && showsKey(model, key)) { return {onScreen: true}; }
        var curves = lab().designCurves(model, state.rates);
        if (curves.problem) { return {handOver: curves.problem}; }
        return {curves: curves, key: key};
    }

    /* Whether every figure on screen (if any) shows the curves of `key`. */
    function showsKey(model, key) {
        return Object.keys(model.figures).every(function (group) {
            var gd = plotted(model.figures[group].graph_id);
            return !gd || gd._fullLayout.datarevision === key;
        });
    }

    /* Whether Dash holds the curves of `key` in every figure, and the screen shows them. */
    function holdsKey(model, key) {
        return Object.keys(model.figures).every(function (group) {
            var id = model.figures[group].graph_id, figure = held(id).figure, gd = plotted(id);
            return figure && figure.layout.datarevision === key && (!gd || gd._fullLayout.datarevision === key);
        });
    }

    // --- drawing on screen ------------------------------------------------------------------

    /* Per figure on screen, the Dash figure whose traces it was given plain arrays from
       (plainTrace): the page draws only onto the figure Dash holds, never onto one that
       dcc.Graph is about to replace. */
    var copiedFrom = new WeakMap(), retryOnRedraw = new WeakSet(), listening = new WeakSet();

    /* Draw `curves` under `key` on every figure of `model` on screen that does not show them yet;
       how many it drew. */
    function show(model, curves, key) {
        var drawn = 0;
        Object.keys(model.figures).forEach(function (group) {
            var id = model.figures[group].graph_id, gd = plotted(id), figure = held(id).figure;
            if (!gd || !figure || gd._fullLayout.datarevision === key) { return; }
            if (gd.data !== figure.data && copiedFrom.get(gd) !== figure.data) {
                drawAfterRedraw(gd); // dcc.Graph has a newer figure to draw first
                return;
            }
            if (gd.data === figure.data) { // leave Dash's objects as Dash holds them
                gd.data = gd.data.map(lab().plainTrace);
                copiedFrom.set(gd, figure.data);
            }
            var frame = animationFrame(gd, curves.freqHz, curves.figures[group], key);
            if (frame) {
                window.Plotly.animate(gd, frame, rules.animation).catch(function () { /* overtaken */ });
                drawn += 1;
            }
        });
        return drawn;
    }

    /* Plotly.animate's frame for figure `gd`: the current traces (by meta), with `key`; null if a
       trace is not in the figure (the callback hands that over). The y ranges stay as drawn until
       the hand-over: Plotly.animate draws a new range as a relayout, which dcc.Graph copies into
       the figure Dash holds (with that figure's old curves) and draws whole. */
    function animationFrame(gd, freqHz, drawn, key) {
        var at = lab().traceIndices(gd), frame = {data: [], traces: [], layout: {datarevision: key}};
        for (var t = 0; t < drawn.traces.length; t++) {
            if (!(drawn.traces[t].meta in at)) { return null; }
            frame.traces.push(at[drawn.traces[t].meta]);
            frame.data.push({x: freqHz.slice(), y: drawn.traces[t].y.slice()});
        }
        return frame;
    }

    function drawAfterRedraw(gd) {
        retryOnRedraw.add(gd);
        if (listening.has(gd)) { return; }
        listening.add(gd);
        gd.on('plotly_afterplot', function () {
            if (retryOnRedraw.delete(gd)) { requestDraw(false); }
        });
    }

    // --- at most once per animation frame -------------------------------------------------

    var DRAW_MEASURE = 'live-curves draw';
    var FRAME_FALLBACK_MS = 100; // a hidden page runs no animation frames
    var frameBusy = false, frameRequested = false, handOverDue = false;

    /* Draw the sliders' rates now if nothing was drawn in this frame (a key press waits for no
       frame), else in the next frame, from the values the handles show then. `moved`: a rate
       slider moved, so Dash must be told once it rests, whatever is drawn. */
    function requestDraw(moved) {
        handOverDue = handOverDue || moved;
        if (frameRequested) { return; }
        if (!frameBusy) { timedDraw(); return; }
        frameRequested = true;
        requestAnimationFrame(drawRequested);
        setTimeout(drawRequested, FRAME_FALLBACK_MS);
    }

    function drawRequested() {
        if (frameRequested) { frameRequested = false; timedDraw(); }
    }

    function timedDraw() {
        frameBusy = true;
        requestAnimationFrame(function () { frameBusy = false; });
        var started = performance.now(), state = shownState(), decision = decide(state, true);
        if (decision.curves && show(state.model, decision.curves, decision.key)) {
            try { // the latest draw's time, for benchmarks/bench_slider_latency.py
                performance.clearMeasures(DRAW_MEASURE);
                performance.measure(DRAW_MEASURE, {start: started, end: performance.now()});
            } catch { /* a browser without User Timing level 3: no figure, same draw */ }
        }
        if (handOverDue || !decision.shown) { scheduleHandOver(); } // Dash does not hold what is shown
    }

    // --- the hand-over to Dash ---------------------------------------------------------------

    var handOverTimer = null;

    /* Hand over once the sliders have rested `hand_over_quiet_ms`: each move puts it off. */
    function scheduleHandOver() {
        handOverDue = false;
        clearTimeout(handOverTimer);
        handOverTimer = setTimeout(handOver, rules.hand_over_quiet_ms);
    }

    function handOver() {
        handOverTimer = null;
        if (!shownState().committed) { // a drag held still: Dash gets its value when it is let go
            handOverTimer = setTimeout(handOver, rules.hand_over_quiet_ms);
            return;
        }
        window.dash_clientside.set_props(page.pageDrawn, {data: {at: Date.now()}});
    }

    function watchRateSliders(records) {
        if (!page) { return; }
        var moved = records.some(function (record) {
            var root = record.target.closest && record.target.closest('.dash-slider-container');
            return root && page.rateElements.has(root.id);
        });
        if (moved) { requestDraw(true); }
    }

    new MutationObserver(watchRateSliders).observe(document.documentElement, {
        subtree: true, attributes: true, attributeFilter: ['aria-valuenow'],
    });

    // --- the page's callback ------------------------------------------------------------------

    /* A component's id and property as one string, as `outputs_list` gives them (the renderer
       marks an output of allow_duplicate as "property@hash"). */
    function outputKey(id, property) {
        if (typeof id !== 'string') {
            id = JSON.stringify(Object.keys(id).sort().map(function (key) { return [key, id[key]]; }));
        }
        return id + '.' + property.split('@')[0];
    }

    /* The callback's answer: each output's value found by its id and property in `values`
       (outputKey -> value), in whatever order the callback lists its outputs. */
    function answerFor(outputsList, values) {
        return outputsList.map(function (output) {
            var key = outputKey(output.id, output.property);
            if (!(key in values)) { throw new Error('live drawing: no value for the output ' + key); }
            return values[key];
        });
    }

    /* The page's callback (components/full_car/callbacks.py), called through ClientsideFunction
       with its arguments, the last the page-rules store's value (its `drawing`:
       live.PAGE_DRAWING). Inputs: the live model and the page-drawn store;
       states: the rate sliders' values and ids, the vehicle's values and ids, the figures_key
       of the whole figures shown, and the ids of the live model, page-drawn, drawn-figures and
       server-draw stores. Outputs, found by id (`model.figures[group].graph_id`,
       `model.outputs`): each figure, the design store, and the status line's text and class.
       Its first call arms this file; a new live model is drawn on screen (or handed to the
       server) at once; the page-drawn store hands Dash what the screen shows. */
    function draw() {
        var args = Array.prototype.slice.call(arguments);
        var pageRules = args.pop();
        return callback.apply(null, [pageRules.drawing].concat(args));
    }

    function callback(drawing, model, _pageDrawn, rateValues, rateIds, vehicleValues, vehicleIds, drawnKey,
        liveModelId, pageDrawnId, drawnFiguresId, serverDrawId) {
        var clientside = window.dash_clientside, context = clientside.callback_context;
        var nothing = context.outputs_list.map(function () { return clientside.no_update; });
        var toServer = function (reason) {
            // In a task of its own: the store is no output of this callback, since update_plots
            // (its reader) writes the live model (its input), and the renderer would hold such
            // a request back as a loop, or drop it from the chain of the server's own answer.
            var asked = {reason: reason, at: Date.now()};
            setTimeout(function () { clientside.set_props(serverDrawId, {data: asked}); }, 0);
            return nothing;
        };
        var first = !page;
        arm({
            liveModel: liveModelId, pageDrawn: pageDrawnId, drawnFigures: drawnFiguresId,
            rateIds: rateIds, vehicleIds: vehicleIds,
        }, drawing);
        // The first call (on loading, after the server drew what a link asks for) arms this file:
        // the figures show the sliders' rates, whatever the renderer lists as its triggers.
        if (first) { return nothing; }
        var triggers = context.triggered.map(function (t) { return t.prop_id; });
        var handedOver = triggers.indexOf(outputKey(pageDrawnId, 'data')) >= 0;
        var byModel = triggers.indexOf(outputKey(liveModelId, 'data')) >= 0;
        var moved = triggers.some(function (id) { return id.charAt(0) === '{'; }); // a rate slider's value
        if (!handedOver && !byModel) { // a rate value Dash got: a move's end, or a callback's
            requestDraw(moved); // drawn already if its handle moved: then cheaply
            return nothing;
        }
        var state = {
            model: model, drawnKey: drawnKey,
            rates: named(rateIds, rateValues), vehicle: named(vehicleIds, vehicleValues),
        };
        if (!handedOver) { // a new live model: whole figures drawn, or a vehicle move's model alone
            var problem = model ? modelProblem(state) : null;
            if (problem && !model.figures_drawn) { return toServer(problem); } // the server draws it whole
            if (moved || (model && !problem)) { requestDraw(moved); } // the handles' rates, on these figures
            return nothing;
        }
        return handOverAnswer(state, context.outputs_list, toServer, nothing);
    }

    /* The answer to the page's hand-over: the rates as Dash holds them (the hand-over waits for
       them) drawn on screen if they are not yet, then the same curves as patches of Dash's
       figures, the design and the status line; or a hand-over to the server. */
    function handOverAnswer(state, outputsList, toServer, nothing) {
        var model = state.model, decision = decide(state);
        if (decision.handOver) { return toServer(decision.handOver); }
        if (decision.shown) { return nothing; }
        show(model, decision.curves, decision.key);
        var figures = {};
        Object.keys(model.figures).forEach(function (group) {
            figures[group] = held(model.figures[group].graph_id).figure;
        });
        var result;
        try {
            result = lab().patchesFor(model, decision.curves, decision.key, figures);
        } catch (error) { // an array the page cannot read
            result = {problem: String(error.message || error)};
        }
        if (result.problem) { return toServer(result.problem); }
        var modalRates = {};
        Object.keys(model.design.modal_rates).forEach(function (name) { modalRates[name] = state.rates[name]; });
        var values = {}, status = model.stable_status;
        Object.keys(model.figures).forEach(function (group) {
            values[outputKey(model.figures[group].graph_id, 'figure')] = result.patches[group];
        });
        values[outputKey(model.outputs.design, 'data')] = Object.assign({}, model.design, {modal_rates: modalRates});
        values[outputKey(model.outputs.status, 'children')] = status.text;
        values[outputKey(model.outputs.status, 'className')] = status.class_name;
        return answerFor(outputsList, values);
    }

    window.dash_clientside = window.dash_clientside || {};
    window.dash_clientside.liveCurves = {draw: draw};
}());
