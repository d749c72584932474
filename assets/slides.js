// Pictures for slides (components/page/graphs.py says how big, components/page/slides.py what goes on
// them): a 16:9 copy of a figure with larger fonts and lines and the design's name in its
// title, made with Plotly.toImage; the figure on screen is left as it is. The camera of a
// graph exported as a slide asks the server for the design's name first; the zip button's
// answer brings every figure of the open tab, which go into one zip with the design's file.
(function () {
    'use strict';

    // --- a zip of stored (uncompressed) files: the format's local headers, central directory
    // and end record (PKWARE APPNOTE 4.3), with the CRC-32 every entry needs.
    var CRC_TABLE = (function () {
        var table = new Uint32Array(256);
        for (var n = 0; n < 256; n += 1) {
            var c = n;
            for (var k = 0; k < 8; k += 1) {
                c = c & 1 ? 0xEDB88320 ^ (c >>> 1) : c >>> 1;
            }
            table[n] = c >>> 0;
        }
        return table;
    }());

    function crc32(bytes) {
        var crc = 0xFFFFFFFF;
        for (var i = 0; i < bytes.length; i += 1) {
            crc = CRC_TABLE[(crc ^ bytes[i]) & 0xFF] ^ (crc >>> 8);
        }
        return (crc ^ 0xFFFFFFFF) >>> 0;
    }

    function dosTime(date) {
        return {
            time: (date.getHours() << 11) | (date.getMinutes() << 5) | (date.getSeconds() >> 1),
            date: ((date.getFullYear() - 1980) << 9) | ((date.getMonth() + 1) << 5) | date.getDate(),
        };
    }

    // files: [{name, bytes}] -> the zip's bytes.
    function zip(files, date) {
        var encoder = new TextEncoder();
        var stamp = dosTime(date || new Date());
        var parts = [];
        var central = [];
        var offset = 0;
        var header = function (size, fields) {
            var buffer = new ArrayBuffer(size);
            var view = new DataView(buffer);
            fields.forEach(function (field) {
                if (field[2] === 4) {
                    view.setUint32(field[0], field[1], true);
                } else {
                    view.setUint16(field[0], field[1], true);
                }
            });
            return new Uint8Array(buffer);
        };
        files.forEach(function (file) {
            var name = encoder.encode(file.name);
            var crc = crc32(file.bytes);
            var size = file.bytes.length;
            var common = [[6, 0x0800, 2], [8, 0, 2], [10, stamp.time, 2], [12, stamp.date, 2], [14, crc, 4],
                [18, size, 4], [22, size, 4], [26, name.length, 2], [28, 0, 2]];
            var local = header(30, [[0, 0x04034B50, 4], [4, 20, 2]].concat(common));
            parts.push(local, name, file.bytes);
            var entry = header(46, [[0, 0x02014B50, 4], [4, 20, 2], [6, 20, 2]].concat(common.map(function (f) {
                return [f[0] + 2, f[1], f[2]];
            }), [[32, 0, 2], [34, 0, 2], [36, 0, 2], [38, 0, 4], [42, offset, 4]]));
            central.push(entry, name);
            offset += local.length + name.length + size;
        });
        var centralSize = central.reduce(function (sum, part) { return sum + part.length; }, 0);
        var end = header(22, [[0, 0x06054B50, 4], [4, 0, 2], [6, 0, 2], [8, files.length, 2],
            [10, files.length, 2], [12, centralSize, 4], [16, offset, 4], [20, 0, 2]]);
        var all = parts.concat(central, [end]);
        var bytes = new Uint8Array(all.reduce(function (sum, part) { return sum + part.length; }, 0));
        var at = 0;
        all.forEach(function (part) {
            bytes.set(part, at);
            at += part.length;
        });
        return bytes;
    }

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
        Object.keys(layout).forEach(function (key) {
            if (/^yaxis\d*$/.test(key)) {  // room for the larger tick labels
                layout[key] = Object.assign({}, layout[key], {automargin: true});
            }
        });
        var margin = layout.margin || {};
        layout.margin = {};
        ['l', 'r', 't', 'b'].forEach(function (side) {
            layout.margin[side] = (margin[side] === undefined ? 80 : margin[side]) * slide.font_scale;
        });
        var title = typeof layout.title === 'string' ? {text: layout.title} : Object.assign({}, layout.title);
        title.text = (title.text ? title.text + ' \u2014 ' : '') + name;
        layout.title = title;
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
            save(zip(files), ready.filename, 'application/zip');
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
    window.rideLab = Object.assign(window.rideLab || {}, {zip: zip, crc32: crc32});
}());
