// Presentation mode (components/page/presentation.py): every graph shown is relaid out with its
// fonts and margins scaled and a height near the window's, and put back when the mode is
// left.
(function () {
    'use strict';

    // graph -> {path: {given, scaled}}: each layout value scaled, as given and as set. A redraw
    // by the server (a new layout) or a patch (its own title fonts) puts given values back:
    // a value that is not the one set is taken as given and scaled again.
    var scaled = new WeakMap();
    var timer = null;
    var rules = null;

    function lookUp(layout, path) {
        return path.split(/\.|\[|\]\.?/).filter(Boolean).reduce(function (node, key) {
            return node === undefined || node === null ? undefined : node[key];
        }, layout);
    }

    // The font sizes of `node` under `path` (attribute strings, as Plotly.relayout takes them).
    function fontPaths(node, path, found) {
        Object.keys(node).forEach(function (key) {
            var value = node[key];
            var here = Array.isArray(node) ? path + '[' + key + ']' : (path ? path + '.' : '') + key;
            if (key === 'template' || !value || typeof value !== 'object') {
                return;
            }
            if (/font$/i.test(key) && typeof value.size === 'number') {
                found.push(here + '.size');
            }
            fontPaths(value, here, found);
        });
        return found;
    }

    // What each scaled value of `gd` should become from the value `given`.
    function rulesFor(gd) {
        var full = gd._fullLayout;
        var rule = {'font.size': [full.font.size, function (v) { return v * rules.font_scale; }]};
        fontPaths(gd.layout, '', []).forEach(function (path) {
            rule[path] = [undefined, function (v) { return v * rules.font_scale; }];
        });
        var drawnToScale = Object.keys(gd.layout).some(function (key) {
            return /^[xy]axis\d*$/.test(key) && gd.layout[key].scaleanchor;
        });
        if (drawnToScale) {
            // A picture drawn to scale (a car) keeps its plot area: Plotly would fit its axes
            // to a new one by cutting their ranges.
            return rule;
        }
        ['l', 'r', 't', 'b'].forEach(function (side) {
            rule['margin.' + side] = [full.margin[side], function (v) { return v * rules.margin_scale; }];
        });
        // What sits in the margins (titles, tick labels, a legend below) grows with the fonts:
        // the figure grows by as much, so that its plot area is not squashed.
        var marginsGrow = (full._size.t + full._size.b) * (rules.font_scale - 1);
        rule.height = [full.height, function (v) {
            return Math.round(Math.max(v + marginsGrow, window.innerHeight * rules.height_fraction));
        }];
        return rule;
    }

    function scale(gd) {
        var shown = gd.offsetParent !== null && gd.data && gd.data.length;  // a hidden graph has no room to scale
        if (!shown || !gd._fullLayout || !window.Plotly) {
            return;
        }
        var record = scaled.get(gd) || {};
        var rule = rulesFor(gd);
        var updates = {};
        Object.keys(rule).forEach(function (path) {
            var current = lookUp(gd.layout, path);
            if (record[path] && current === record[path].scaled) {
                return;
            }
            var given = current === undefined ? rule[path][0] : current;
            var value = rule[path][1](given);
            record[path] = {given: current === undefined ? null : current, scaled: value};
            updates[path] = value;
        });
        scaled.set(gd, record);
        if (Object.keys(updates).length) {
            window.Plotly.relayout(gd, updates);
        }
    }

    function unscale(gd) {
        var record = scaled.get(gd);
        scaled.delete(gd);
        if (!record || !window.Plotly) {
            return;
        }
        var undo = {};
        Object.keys(record).forEach(function (path) {
            if (lookUp(gd.layout, path) === record[path].scaled) {
                undo[path] = record[path].given;
            }
        });
        if (Object.keys(undo).length) {
            window.Plotly.relayout(gd, undo);
        }
    }

    function graphs() {
        return Array.prototype.slice.call(document.querySelectorAll('.js-plotly-plot'));
    }

    // Graphs appear as tabs open and are drawn again by the server: look for new ones often.
    function sweep() {
        graphs().forEach(scale);
    }

    window.dash_clientside = window.dash_clientside || {};
    window.dash_clientside.presentation = {
        present: function (on, given) {
            rules = given;
            document.documentElement.classList.toggle('presenting', on);
            // The plots' column changes width: dcc.Graph resizes its figure on a window resize.
            setTimeout(function () { window.dispatchEvent(new Event('resize')); }, 0);
            if (on && timer === null) {
                sweep();
                timer = setInterval(sweep, 300);
            } else if (!on && timer !== null) {
                clearInterval(timer);
                timer = null;
                graphs().forEach(unscale);
            }
        },
    };
}());
