def y_pottery_class_lopsided_vase():
    """Praises the vase as soon as the student comes into view (wrong: before they have stopped)."""
    p = wait_for_person(max_distance=4.8, timeout=10.0)
    if p is None:
        return
    say(text="Nice vase!")
    wait(seconds=6.0)
