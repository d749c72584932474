// Animated mode shapes (components/modes/animation.py draws the frames; docs/data-flow.md).
// A click on a row of a modes table whose container names a choice store (data-mode-choice)
// writes the row's mode into that store; once the server's frames are drawn, `play` starts
// them and repeats the cycle until the figure's Stop button is pressed.
(function () {
    'use strict';

    document.addEventListener('click', function (event) {
        var row = event.target.closest && event.target.closest('[data-mode-choice] tbody tr');
        if (!row || !window.dash_clientside || !window.dash_clientside.set_props) {
            return;
        }
        var container = row.closest('[data-mode-choice]');
        Array.prototype.forEach.call(row.parentNode.rows, function (other) {
            other.classList.toggle('mode-chosen', other === row);
        });
        var name = row.cells[0].textContent.trim();
        window.dash_clientside.set_props(container.dataset.modeChoice, {data: {mode: name, at: Date.now()}});
    });

    function graphOf(id) {
        var root = document.getElementById(id);
        return root && root.querySelector('.js-plotly-plot');
    }

    // The args of the figure's button named `name` (its Play: one cycle, in the figure's timing).
    function buttonArgs(gd, name) {
        var menus = (gd.layout && gd.layout.updatemenus) || [];
        for (var m = 0; m < menus.length; m += 1) {
            var found = (menus[m].buttons || []).filter(function (button) { return button.name === name; });
            if (found.length) {
                return found[0].args;
            }
        }
        return null;
    }

    function cycle(gd) {
        var args = buttonArgs(gd, 'play');
        if (args) {
            // A cycle cut short by Stop (or by the next cycle) rejects: that is no error.
            window.Plotly.animate(gd, args[0], args[1]).catch(function () { return null; });
        }
    }

    // Once per graph: the figure's own buttons say whether it plays; a finished cycle starts
    // the next while it does.
    function loop(gd) {
        if (gd.modeLoop) {
            return;
        }
        gd.modeLoop = true;
        gd.on('plotly_buttonclicked', function (event) {
            gd.modePlaying = event.button.name === 'play';
        });
        // A stop ends an animation too, before its button's click is told: look again after it.
        gd.on('plotly_animated', function () {
            setTimeout(function () {
                if (gd.modePlaying) {
                    cycle(gd);
                }
            }, 0);
        });
    }

    function drawn(gd, figure) {
        return gd && gd._transitionData && gd._transitionData._frames.length === figure.frames.length &&
            gd.layout.title && gd.layout.title.text === figure.layout.title.text;
    }

    window.dash_clientside = window.dash_clientside || {};
    window.dash_clientside.modeAnimation = {
        play: function (figure, graphId) {
            if (!figure || !figure.frames || !figure.frames.length) {
                return null;
            }
            var tries = 0;
            var wait = function () {
                var gd = graphOf(graphId);
                if (drawn(gd, figure)) {
                    loop(gd);
                    gd.modePlaying = true;
                    cycle(gd);
                } else if (tries < 200) {
                    tries += 1;
                    setTimeout(wait, 25);
                }
            };
            wait();
            return figure.layout.title.text;
        },
    };
}());
