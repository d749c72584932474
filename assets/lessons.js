/*
 * Lessons (components/lessons/bar.py): keys that press the lessons bar's buttons, so that a
 * lecturer steps through the lessons and flips A and B from the keyboard or a clicker. Each
 * button lists its keys in its data-lesson-keys attribute (the one place they are defined);
 * no key acts while the user types in a box, a menu or a text field, or holds a modifier.
 */
(function () {
    'use strict';

    function typing(target) {
        if (!target || !target.tagName) { return false; }
        var tag = target.tagName.toLowerCase();
        return tag === 'input' || tag === 'textarea' || tag === 'select' || target.isContentEditable;
    }

    function buttonFor(key) {
        var buttons = document.querySelectorAll('[data-lesson-keys]');
        for (var i = 0; i < buttons.length; i += 1) {
            if (buttons[i].getAttribute('data-lesson-keys').split(' ').indexOf(key) >= 0) { return buttons[i]; }
        }
        return null;
    }

    document.addEventListener('keydown', function (event) {
        if (event.defaultPrevented || event.ctrlKey || event.altKey || event.metaKey || typing(event.target)) {
            return;
        }
        var button = buttonFor(event.key);
        if (button) {
            event.preventDefault();
            button.click();
        }
    });
}());
