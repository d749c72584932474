"""The lessons in the library: a notebook reruns each from `vm.LESSONS` and reads its verdict's
numbers by short keys; the page's steps are those lessons."""

from __future__ import annotations

import re

import pytest

import vehicle_model as vm
from components.lessons import steps as lesson_steps

ROAD = vm.Road.iso8608("C", speed_kmh=80)
QUICK = [key for key in vm.LESSONS if key != "semi_active"]  # that one simulates three drives


def test_the_page_steps_are_the_library_lessons_in_order():
    assert len(lesson_steps.STEPS) == len(vm.LESSONS)
    for page, lesson in zip(lesson_steps.STEPS, vm.LESSONS.values(), strict=True):
        assert vars(page.a) == vars(lesson.a) and vars(page.b) == vars(lesson.b)
        assert page.verdict is lesson.verdict and page.uses_road == lesson.uses_road
        if not lesson.a.quarter:
            assert page.a.full_car().suspension == lesson.a.car().suspension


@pytest.mark.parametrize("key", QUICK)
def test_a_lesson_reruns_from_the_library_and_its_numbers_have_short_keys(key):
    lesson = vm.LESSONS[key]
    verdict = lesson.run(ROAD)
    a, b = lesson.designs()
    direct = lesson.verdict(a, b, ROAD) if lesson.uses_road else lesson.verdict(a, b)
    assert verdict.numbers == direct.numbers and verdict.holds == direct.holds
    keys = verdict.keys()
    assert len(set(keys)) == len(keys) == len(verdict.numbers)
    for number in verdict.numbers:
        assert re.fullmatch(r"[a-z][a-z0-9_]*(_A|_B)?", number.key), number.key
        assert verdict[number.key] == number.value == verdict[number.label]


def test_a_key_that_is_not_there_lists_the_keys():
    verdict = vm.LESSONS["coupling"].run()
    with pytest.raises(KeyError, match="allowed bounce_centre_A, bounce_centre_B"):
        verdict["driver a_w"]
