/*
 * Number boxes (components/page/number_boxes.py): the text a box shows for its slider's value, and
 * the box following its slider's handle as it moves.
 * A value just typed and applied stays as typed. Any other shows with six significant
 * digits, as a person reads and retypes a rate: 213909.99999999997 (the float noise of a
 * conversion) as 213910. Plain digits where they are short, else an exponent (3e10, 2.5e-5).
 */
(function () {
    'use strict';

    function boxText(value, text) {
        if (typeof value !== 'number' || !isFinite(value)) { return ''; }
        if (typeof text === 'string' && text.trim() !== '' && Number(text.replace(/ /g, '')) === value) {
            return text;
        }
        var rounded = Number(value.toPrecision(6));
        var magnitude = Math.abs(rounded);
        if (magnitude !== 0 && (magnitude >= 1e7 || magnitude < 1e-4)) {
            return rounded.toExponential().replace('e+', 'e');
        }
        return String(rounded);
    }

    /* Each box follows its slider's handle as it moves (aria-valuenow), in the page: a slider that
       gives Dash its value only when a move ends (controls.PAGE_DRAWN_KINDS) would otherwise show
       the value it had before the drag until it is let go. A box being typed in is left alone. */
    function followHandles(records) {
        records.forEach(function (record) {
            var row = record.target.closest && record.target.closest('.param-inputs');
            var box = row && row.querySelector('.param-box input, input.param-box');
            if (!box || box === document.activeElement) { return; }
            var shown = boxText(Number(record.target.getAttribute('aria-valuenow')), box.value);
            if (shown !== box.value) { box.value = shown; }
        });
    }

    new MutationObserver(followHandles).observe(document.documentElement, {
        subtree: true, attributes: true, attributeFilter: ['aria-valuenow'],
    });

    window.rideLab = Object.assign(window.rideLab || {}, {boxText: boxText});
}());
