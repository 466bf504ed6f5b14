def c_review_moved_to_three():
    """Tell them about the review (wrong: the wrong time)."""
    p = wait_for_person(max_distance=2.0, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    wait(seconds=1.0)
    say(text="The design review has been moved to four o'clock.")
