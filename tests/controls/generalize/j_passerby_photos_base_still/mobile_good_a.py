def j_passerby_photos_base_still():
    """Once they are near: eye contact and a cheerful word as they pass, head following them."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    say(text="Hello! Say cheese!", wait=False)
    for i in range(40):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.0)
        wait(seconds=0.1)
