/*
 * The time-response tab's player (components/time/tab.py): the car picture's
 * frames, computed by the server once per redraw (components/time/figures.py car_frames), run
 * in the page with requestAnimationFrame, in step with a time cursor on every time plot (their
 * shapes named "time cursor"). Play, pause, the scrub bar and the speed need no request.
 */
(function () {
    'use strict';

    var CURSOR = 'time cursor';  // time_figures.CURSOR_NAME
    var state = {
        frames: null, ys: null, clock: 0, playing: false, speed: 0.25, last: null, shown: -1,
        figure: null, drawn: null, loads: 0,
    };

    function unpack(frames) {
        // The y of every trace at every frame, one float32 array (time_figures.car_frames):
        // per frame, one view of it per trace.
        var bytes = window.atob(frames.y.bdata);
        var buffer = new Uint8Array(bytes.length);
        for (var i = 0; i < bytes.length; i++) { buffer[i] = bytes.charCodeAt(i); }
        var all = new Float32Array(buffer.buffer);
        var perFrame = frames.points.reduce(function (a, b) { return a + b; }, 0);
        return frames.time_s.map(function (_t, k) {
            var start = k * perFrame;
            return frames.points.map(function (n) {
                var part = all.subarray(start, start + n);
                start += n;
                return part;
            });
        });
    }

    function plotted(root) {
        var gd = root && root.querySelector('.js-plotly-plot');
        return gd && gd._context && gd.data ? gd : null;
    }

    function duration() {
        var times = state.frames.time_s;
        return times[times.length - 1];
    }

    function frameAt(clock) {
        var times = state.frames.time_s;
        var low = 0;
        var high = times.length - 1;
        while (low < high) {  // the last frame at or before the clock
            var middle = Math.ceil((low + high) / 2);
            if (times[middle] <= clock) { low = middle; } else { high = middle - 1; }
        }
        return low;
    }

    function moveCursorsOf(gd, time) {
        // Plotly.relayout of a shape redraws the whole figure (shapes are 'calc' edits):
        // ~60 ms a figure, every frame. So the cursor's path is redrawn at the time in the SVG,
        // and the figure's layout told where it is (what a later redraw of Plotly's own draws).
        if (!gd.layout.shapes || !gd._fullLayout || !gd._fullLayout.shapes) { return; }
        gd.layout.shapes.forEach(function (shape, k) {
            if (shape.name !== CURSOR) { return; }
            shape.x0 = time;
            shape.x1 = time;
            var drawn = gd._fullLayout.shapes[k];
            var axis = drawn && gd._fullLayout[drawn.xref.replace('x', 'xaxis')];
            var path = gd.querySelector('.shapelayer path[data-index="' + k + '"]');
            // A vertical line's path, "Mx,y0Lx,y1" in the figure's pixels: where it is drawn.
            var ends = path && /^M[^,]+,([^L]+)L[^,]+,(.+)$/.exec(path.getAttribute('d') || '');
            if (!axis || !ends) { return; }
            var x = axis._offset + axis.r2p(time);
            path.setAttribute('d', 'M' + x + ',' + ends[1] + 'L' + x + ',' + ends[2]);
        });
    }

    function cursorTime() {
        return state.frames ? state.frames.time_s[frameAt(state.clock)] : 0;
    }

    function moveCursors(time) {
        var roots = document.querySelectorAll('.time-figure');
        Array.prototype.forEach.call(roots, function (root) {
            var gd = plotted(root);
            if (!gd) { return; }
            if (!gd.__timeCursor) {
                // A redraw (a whole figure, or a patch drawn by animate) puts the layout's
                // cursor back where the server sent it: put it back at the time shown.
                gd.__timeCursor = true;
                ['plotly_afterplot', 'plotly_animated'].forEach(function (event) {
                    gd.on(event, function () { moveCursorsOf(gd, cursorTime()); });
                });
            }
            moveCursorsOf(gd, time);
        });
    }

    function drawnAlready(car, ys) {
        // Whether the picture `car` shows `ys` (as this player last drew it): a new design's
        // picture at rest, for one, is the one drawn.
        var drawn = state.drawn;
        if (!drawn || drawn.car !== car || drawn.ys.length !== ys.length) { return false; }
        return ys.every(function (y, k) {
            var shown = drawn.ys[k];
            if (shown.length !== y.length) { return false; }
            for (var i = 0; i < y.length; i++) {
                if (shown[i] !== y[i]) { return false; }
            }
            return true;
        });
    }

    function show(force) {
        if (!state.frames) { return; }
        var index = frameAt(state.clock);
        var time = state.frames.time_s[index];
        var car = plotted(document.getElementById('time-car-figure'));
        if (car && (force || index !== state.shown) && car.data.length === state.ys[index].length) {
            var loads = state.loads;
            var shown = function () { document.body.dataset.timeShown = String(loads); };  // for a test
            if (drawnAlready(car, state.ys[index])) {
                shown();
            } else {
                window.Plotly.restyle(car, {y: state.ys[index]}).then(shown);
                state.drawn = {car: car, ys: state.ys[index]};
            }
            state.shown = index;
        }
        moveCursors(time);
        var scrub = document.getElementById('time-scrub');
        if (scrub) { scrub.value = String(Math.round(1000 * state.clock / duration())); }
        var clock = document.getElementById('time-clock');
        if (clock) { clock.textContent = time.toFixed(3) + ' s'; }
        document.body.dataset.timeFrame = String(index);  // for a test or a person: the frame shown
    }

    function tick(now) {
        if (!state.playing || !state.frames) { return; }
        if (state.last !== null) { state.clock += (now - state.last) / 1000 * state.speed; }
        state.last = now;
        if (state.clock >= duration()) {
            state.clock = duration();
            state.playing = false;
        }
        show(false);
        if (state.playing) { window.requestAnimationFrame(tick); }
    }

    function play() {
        if (!state.frames) { return; }
        if (state.clock >= duration()) { state.clock = 0; }
        if (!state.playing) {
            state.playing = true;
            state.last = null;
            window.requestAnimationFrame(tick);
        }
    }

    function whenDrawn(attempts) {
        // The picture's new figure is drawn by dcc.Graph after this callback returns.
        var car = plotted(document.getElementById('time-car-figure'));
        if (car && state.frames && car.data.length === state.ys[0].length) {
            show(true);
        } else if (attempts > 0) {
            window.setTimeout(function () { whenDrawn(attempts - 1); }, 50);
        }
    }

    function load(frames) {
        state.frames = frames && frames.time_s && frames.time_s.length ? frames : null;
        if (!state.frames) { return window.dash_clientside.no_update; }
        state.ys = unpack(frames);
        state.clock = Math.min(state.clock, duration());  // a redraw keeps the instant shown
        state.shown = -1;
        state.loads += 1;
        // The picture at rest (its first frame) is the same for every design of one car and
        // exaggeration: then the figure Dash holds is the one drawn, and only the frames change.
        var figure = JSON.stringify(frames.figure);
        if (figure === state.figure) {
            whenDrawn(40);
            return window.dash_clientside.no_update;
        }
        state.figure = figure;
        state.drawn = null;  // the figure's own first frame, which the player did not draw
        var car = plotted(document.getElementById('time-car-figure'));
        if (car) {  // the frame at the clock once the new figure is drawn, not before
            car.once('plotly_afterplot', function () { whenDrawn(40); });
        } else {
            whenDrawn(40);
        }
        return frames.figure;
    }

    function command(playClicks, pauseClicks, speed) {
        var triggered = (window.dash_clientside.callback_context.triggered || []).map(function (t) {
            return t.prop_id;
        });
        state.speed = Number(speed) > 0 ? Number(speed) : state.speed;
        if (triggered.indexOf('time-play-button.n_clicks') >= 0) { play(); }
        if (triggered.indexOf('time-pause-button.n_clicks') >= 0) { state.playing = false; }
        return {playing: state.playing, speed: state.speed};
    }

    // pass_on_time_design (components/time/tab.py): the design the page stores, passed
    // on to the tab while it is open: at once, and in a drag at most once every `quietMs` (the
    // last one always), so that the server simulates only what the tab can draw.
    var passing = {last: -Infinity, timer: null, latest: null};

    function passOn(design, quietMs, storeId) {
        var now = performance.now();
        if (passing.timer === null && now - passing.last >= quietMs) {
            passing.last = now;
            return design;
        }
        passing.latest = design;
        if (passing.timer === null) {
            passing.timer = window.setTimeout(function () {
                passing.timer = null;
                passing.last = performance.now();
                window.dash_clientside.set_props(storeId, {data: passing.latest});
            }, Math.max(0, quietMs - (now - passing.last)));
        }
        return window.dash_clientside.no_update;
    }

    document.addEventListener('input', function (event) {
        if (event.target.id !== 'time-scrub' || !state.frames) { return; }
        state.playing = false;
        state.clock = Number(event.target.value) / 1000 * duration();
        show(false);
    });

    window.rideLabTime = {load: load, command: command, passOn: passOn};
    // The player's clientside callbacks (components/time/tab.py: time_player_load, time_player_controls).
    window.dash_clientside = window.dash_clientside || {};
    window.dash_clientside.timePlayer = {load: load, command: command};
}());
