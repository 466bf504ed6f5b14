def wait_patiently(seconds: float = 5.0, color: str = "white"):
    """Wait patiently: calmly wait for a while, keeping an eye on the person, with a soft, slow breathing light.

    seconds: 1.0..30.0 s
    color: colour
    """
    set_light(color=color, pattern="pulse", brightness=0.3, duration=seconds)
    for i in range(max(1, int(round(seconds / 0.5)))):
        person = nearest_person()
        if person is not None:
            look_at_person(person=person, speed=1.0)
        wait(seconds=0.5)
