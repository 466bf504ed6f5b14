def wait_patiently(seconds: float = 5.0):
    """Wait patiently: calmly wait for a while, keeping an eye on the person, antennas slowly breathing.

    seconds: 1.0..30.0 s
    """
    for i in range(max(1, int(round(seconds / 0.5)))):
        person = nearest_person()
        if person is not None:
            look_at_person(person=person, duration=0.2)
        spread = 0.15 if i % 4 < 2 else 0.0
        set_antennas(left=spread, right=spread, duration=0.1)
        wait(seconds=0.2)
