/* The page's plumbing that runs in the browser: named clientside callbacks under
 * window.dash_clientside.page, each registered through ClientsideFunction beside the server
 * callbacks it serves (the Python module is named at each function). None holds a constant of
 * the page: what each needs (a tab's id, a delay, the time tab's event groups) comes as data,
 * the page-rules store's value (components/page/rules.py), its last argument. */
(function () {
    'use strict';

    var clientside = function () { return window.dash_clientside; };
    var outputs = function () { return clientside().callback_context.outputs_list; };
    var idKey = function (id) { // as Dash writes a component id into the page
        return typeof id === 'string' ? id : JSON.stringify(id, Object.keys(id).sort());
    };

    /* components/page/pass_on.py: the drawn design, passed on to the output's store only while
       the tab the rules name for that store is open (set off by the design, the tab strip and
       the baseline: a new object each time, so that the tab's view always follows). */
    function passOnWhileTabOpen(design, tab, baseline, rules) {
        if (tab !== rules.pass_on_tabs[outputs().id]) { return clientside().no_update; }
        return {design: design, baseline: baseline};
    }

    /* components/page/pass_on.py: the drawn design, passed on while a choice (a lesson step, a
       mode to animate) holds something. */
    function passOnWhileChosen(design, choice) {
        return choice !== null && choice !== undefined ? design : clientside().no_update;
    }

    /* components/full_car/callbacks.py, pass_on_drawn_design: the design passed on once its
       plots are drawn (two animation frames) and no newer design has come for
       `drawn_design_quiet_ms`; an older one answers no update. A hidden page runs no animation
       frames: after `hidden_page_ms` it is passed on all the same. */
    var designsStored = 0;
    function passOnDrawnDesign(design, rules) {
        var mine = designsStored += 1;
        return new Promise(function (resolve) {
            var done = function () {
                setTimeout(function () {
                    resolve(mine === designsStored ? design : clientside().no_update);
                }, rules.drawn_design_quiet_ms);
            };
            var hidden = setTimeout(done, rules.hidden_page_ms);
            requestAnimationFrame(function () {
                requestAnimationFrame(function () { clearTimeout(hidden); done(); });
            });
        });
    }

    /* components/page/downloads.py, set_export_format: the modebar camera of every graph exports
       PNG or SVG. dcc.Graph re-plots when its figure changes, not its config: the new config is
       kept in its props (for a graph drawn later) and handed to each graph already drawn with
       Plotly.react, plotly.js's own way to change the config of a plotted graph. */
    function setExportFormat(format) {
        var configs = Array.prototype.slice.call(arguments, 1);
        var configFor = function (config) {
            var options = Object.assign({}, (config || {}).toImageButtonOptions, {format: format});
            return Object.assign({}, config, {toImageButtonOptions: options});
        };
        var apply = function (output, config) {
            var root = document.getElementById(idKey(output.id));
            var gd = root && root.querySelector('.js-plotly-plot');
            if (gd && gd._context && window.Plotly) { // drawn: the camera reads the config Plotly holds
                var held = gd._context.toImageButtonOptions || {};
                if (held.format !== format) {
                    var plottedConfig = Object.assign({}, config, {typesetMath: gd._context.typesetMath});
                    window.Plotly.react(gd, gd.data, gd.layout, plottedConfig);
                }
            }
            return config;
        };
        var listed = outputs();
        return configs.map(function (config, k) {
            if (Array.isArray(config)) { // a pattern of graphs
                return config.map(function (one, j) { return apply(listed[k][j], configFor(one)); });
            }
            return apply(listed[k], configFor(config));
        });
    }

    /* components/page/downloads.py, hide_full_car_actions: the action bar's full-car actions are
       shown only while a tab of the full car is open (the quarter-car tab has its own). */
    function hideFullCarActions(tab, rules) {
        var style = rules.full_car_tabs.indexOf(tab) >= 0 ? {} : {display: 'none'};
        return outputs().map(function () { return style; });
    }

    /* components/page/number_boxes.py, show_slider_value: the box shows the slider's value as it
       moves (assets/number_boxes.js writes the text); a value just typed and applied keeps its
       box and note. */
    function showSliderValue(value, text) {
        var shown = window.rideLab.boxText(value, text);
        if (shown === text) {
            var keep = clientside().no_update;
            return [keep, keep, keep];
        }
        return [shown, 'param-box', ''];
    }

    /* components/page/presentation.py, present: the page's class, and assets/presentation.js
       started or stopped with the mode's rules. */
    function present(value, rules) {
        var on = (value || []).indexOf(rules.presentation.on) >= 0;
        clientside().presentation.present(on, rules.presentation.rules);
        return on ? 'page presenting' : 'page';
    }

    /* components/page/link_callbacks.py, show_address_query: the address bar shows the query,
       replacing the history entry (not pushing one, as writing dcc.Location's search does), so
       that Back does not step through every slider position; no server callback follows. */
    function showAddressQuery(search) {
        if (search && window.location.search !== search) {
            window.history.replaceState(window.history.state, '', search);
        }
    }

    /* components/time/tab.py, pass_on_time_design: a design change, the tab opened or the
       baseline changed, passed on to the time tab only while it is open, in a drag at most every
       `pass_on_quiet_ms` (assets/time_player.js). */
    function passOnTimeDesign(design, tab, baseline, rules) {
        if (tab !== rules.time.tab) { return clientside().no_update; }
        var passed = {design: design, baseline: baseline};
        return window.rideLabTime.passOn(passed, rules.time.pass_on_quiet_ms, outputs().id);
    }

    /* components/time/tab.py, show_event_groups: only the boxes of the chosen event shown. */
    function showEventGroups(event, rules) {
        return outputs().map(function (output) {
            return rules.time.event_groups[output.id].indexOf(event) >= 0 ? {} : {display: 'none'};
        });
    }

    /* components/page/upload.py, accept_upload: an uploaded file (a base64 data URL) passed on
       within `upload.max_bytes`; a larger one answered with the rules' message instead. */
    function acceptUpload(contents, filename, rules) {
        var encoded = (contents || '').split(',').pop();
        var padding = (encoded.match(/=*$/) || [''])[0].length;
        var bytes = Math.floor(encoded.length * 3 / 4) - padding;
        if (bytes <= rules.upload.max_bytes) {
            return [contents, clientside().no_update, clientside().no_update];
        }
        var message = rules.upload.too_large
            .replace('{name}', filename)
            .replace('{size_kB}', String(Math.round(bytes / 1000)));
        return [clientside().no_update, message, 'load-message error'];
    }

    window.dash_clientside = window.dash_clientside || {};
    window.dash_clientside.page = {
        passOnWhileTabOpen: passOnWhileTabOpen,
        passOnWhileChosen: passOnWhileChosen,
        passOnDrawnDesign: passOnDrawnDesign,
        setExportFormat: setExportFormat,
        hideFullCarActions: hideFullCarActions,
        showSliderValue: showSliderValue,
        present: present,
        showAddressQuery: showAddressQuery,
        passOnTimeDesign: passOnTimeDesign,
        showEventGroups: showEventGroups,
        acceptUpload: acceptUpload,
    };
}());
