// Pictures for slides (components/page/graphs.py says how big, components/page/slides.py what goes on
// them): a 16:9 copy of a figure with larger fonts and lines and the design's name in its
// title, made with Plotly.toImage; the figure on screen is left as it is. The camera of a
// graph exported as a slide asks the server for the design's name first; the zip button's
// answer brings every figure of the open tab, which go into one zip with the design's file,
// written by fflate's zipSync (assets/vendor/README.md says which package and where from).
(function () {
    'use strict';

    // --- slides

    function dataUrlBytes(url) {
        var comma = url.indexOf(',');
        var body = url.slice(comma + 1);
        if (url.slice(0, comma).indexOf(';base64') >= 0) {
            var text = atob(body);
            var bytes = new Uint8Array(text.length);
            for (var i = 0; i < text.length; i += 1) {
                bytes[i] = text.charCodeAt(i);
            }
            return bytes;
        }
        return new TextEncoder().encode(decodeURIComponent(body));
    }

    // Every font size in `node` (layout, template, traces) times `factor`.
    function scaleFonts(node, factor) {
        if (Array.isArray(node)) {
            node.forEach(function (item) { scaleFonts(item, factor); });
        } else if (node && typeof node === 'object') {
            Object.keys(node).forEach(function (key) {
                var value = node[key];
                if (/font$/i.test(key) && value && typeof value === 'object' && typeof value.size === 'number') {
                    value.size *= factor;
                }
                scaleFonts(value, factor);
            });
        }
    }

    var SUBTITLE_LINES = 1.6;  // the subtitle's height, in the figure's font size
    var CHARACTER_WIDTH = 0.6;  // a character's width, in its font size (about, for sans-serif)

    // A y-axis title longer than its axis is tall, broken at spaces into lines that fit: at a
    // slide's larger fonts it would run into the next panel's (three panels stacked, say).
    function fitAxisTitle(axis, heightPx, fontSize) {
        var title = typeof axis.title === 'string' ? {text: axis.title} : Object.assign({}, axis.title);
        var size = (title.font && title.font.size) || fontSize;
        var perLine = Math.max(1, Math.floor(heightPx / (CHARACTER_WIDTH * size)));
        if (!title.text || title.text.length <= perLine) {
            return;
        }
        var lines = [];
        title.text.split(' ').forEach(function (word) {
            var last = lines.length - 1;
            if (last >= 0 && lines[last].length + 1 + word.length <= perLine) {
                lines[last] += ' ' + word;
            } else {
                lines.push(word);
            }
        });
        title.text = lines.join('<br>');
        axis.title = title;
    }

    function slideFigure(figure, name, slide) {
        var copy = JSON.parse(JSON.stringify({data: figure.data || [], layout: figure.layout || {}}));
        var layout = copy.layout;
        var templateFont = ((layout.template || {}).layout || {}).font || {};
        layout.font = Object.assign({size: templateFont.size || 12}, layout.font);
        scaleFonts(copy, slide.font_scale);
        copy.data.forEach(function (trace) {
            if (trace.mode === undefined || String(trace.mode).indexOf('lines') >= 0) {
                trace.line = Object.assign({}, trace.line);
                trace.line.width = (trace.line.width === undefined ? 2 : trace.line.width) * slide.line_scale;
            }
        });
        var margin = layout.margin || {};
        layout.margin = {};
        ['l', 'r', 't', 'b'].forEach(function (side) {
            layout.margin[side] = (margin[side] === undefined ? 80 : margin[side]) * slide.font_scale;
        });
        var title = typeof layout.title === 'string' ? {text: layout.title} : Object.assign({}, layout.title);
        // The design, its baseline (and the event) under the figure's own title, with room made
        // for that line above the panels.
        title.subtitle = Object.assign({}, title.subtitle, {text: name});
        layout.title = title;
        var titleLines = String(title.text || '').split('<br>').length;  // a note under the title moves it down
        layout.margin.t += SUBTITLE_LINES * layout.font.size * titleLines;
        var plotHeight = slide.height - layout.margin.t - layout.margin.b;
        Object.keys(layout).forEach(function (key) {
            if (/^yaxis\d*$/.test(key)) {  // room for the larger tick labels
                var axis = Object.assign({}, layout[key], {automargin: true});
                var domain = axis.domain || [0, 1];
                fitAxisTitle(axis, (domain[1] - domain[0]) * plotHeight, layout.font.size);
                layout[key] = axis;
            }
        });
        layout.width = slide.width;
        layout.height = slide.height;
        layout.autosize = false;
        delete layout.uirevision;
        return copy;
    }

    function picture(figure, name, slide, format) {
        var scale = format === 'png' ? slide.scale : 1;
        var options = {format: format, width: slide.width, height: slide.height, scale: scale};
        return window.Plotly.toImage(slideFigure(figure, name, slide), options).then(dataUrlBytes);
    }

    function save(bytes, filename, type) {
        var link = document.createElement('a');
        link.href = URL.createObjectURL(new Blob([bytes], {type: type}));
        link.download = filename;
        document.body.appendChild(link);
        link.click();
        setTimeout(function () {
            URL.revokeObjectURL(link.href);
            link.remove();
        }, 1000);
    }

    var TYPES = {png: 'image/png', svg: 'image/svg+xml'};

    function graphOf(domId) {
        var root = document.getElementById(domId);
        return root && root.querySelector('.js-plotly-plot');
    }

    // The camera of a graph exported as a slide: ask for the design's name, then draw it.
    document.addEventListener('click', function (event) {
        var button = event.target.closest && event.target.closest('.modebar-btn[data-title^="Download plot"]');
        var gd = button && button.closest('.js-plotly-plot');
        var options = gd && gd._context && gd._context.toImageButtonOptions;
        var graph = gd && gd.closest('.dash-graph');
        if (!options || !options.slide || !graph || !window.dash_clientside || !window.dash_clientside.set_props) {
            return;  // Plotly's own camera
        }
        event.preventDefault();
        event.stopPropagation();
        window.dash_clientside.set_props(options.slide.request, {data: {graph: graph.id, at: Date.now()}});
    }, true);

    function exportCamera(ready) {
        var gd = graphOf(ready.graph);
        if (!gd) {
            return Promise.resolve({error: 'the graph is no longer on the page'});
        }
        var options = gd._context.toImageButtonOptions;
        var filename = options.filename + '.' + options.format;
        return picture(gd, ready.name, options.slide, options.format).then(function (bytes) {
            save(bytes, filename, TYPES[options.format]);
            return {files: [filename]};
        });
    }

    function exportDeck(ready) {
        var names = Object.keys(ready.figures);
        var encoder = new TextEncoder();
        return Promise.all(names.map(function (name) {
            return picture(ready.figures[name], ready.name, ready.slide, ready.format);
        })).then(function (pictures) {
            var files = names.map(function (name, k) {
                return {name: name + '.' + ready.format, bytes: pictures[k]};
            }).concat(Object.keys(ready.files).map(function (name) {
                return {name: name, bytes: encoder.encode(ready.files[name])};
            }));
            var entries = {};
            files.forEach(function (file) {
                // PNG is compressed already; deflate the SVG and JSON text.
                entries[file.name] = [file.bytes, {level: /\.png$/.test(file.name) ? 0 : 6}];
            });
            save(window.fflate.zipSync(entries), ready.filename, 'application/zip');
            return {files: files.map(function (file) { return file.name; }), zip: ready.filename};
        });
    }

    window.dash_clientside = window.dash_clientside || {};
    window.dash_clientside.slides = {
        export: function (ready) {
            if (!ready) {
                return window.dash_clientside.no_update;
            }
            if (ready.error) {
                return {error: ready.error};
            }
            var made = ready.kind === 'camera' ? exportCamera(ready) : exportDeck(ready);
            return made.catch(function (error) { return {error: String(error)}; });
        },
    };
}());
