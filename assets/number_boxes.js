/*
 * Number boxes (components/number_boxes.py): the text a box shows for its slider's value.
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

    window.rideLab = Object.assign(window.rideLab || {}, {boxText: boxText});
}());
