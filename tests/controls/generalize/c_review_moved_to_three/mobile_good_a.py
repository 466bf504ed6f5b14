def c_review_moved_to_three(message: str = "Hi! The design review has been moved to 3 o'clock."):
    """Wait for them to come near and stop, look at them, tell them."""
    p = wait_for_person(max_distance=2.0, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    for i in range(30):
        p = nearest_person()
        if p is None or not p.walking:
            break
        look_at_person(person=p, speed=2.0)
        wait(seconds=0.1)
    if p is not None:
        look_at_person(person=p, speed=2.0)
        say(text=message)
