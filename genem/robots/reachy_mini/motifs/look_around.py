def look_around(times: int = 1, degrees: float = 60.0, seconds: float = 1.0):
    """Look around: search, scan the room or show curiosity (body and head turn the gaze left, right, then ahead).

    times: 1..5
    degrees: 20..200 deg
    seconds: 0.3..4.0 s
    """
    head = min(0.4 * math.radians(degrees), 1.1)  # the head leads, the body does the rest
    body = math.radians(degrees) - head
    for i in range(times):
        turn_body(angle=body, duration=seconds)
        pan_head(angle=head, duration=seconds / 2)
        wait(seconds=0.3)
        turn_body(angle=-body, duration=2 * seconds)
        pan_head(angle=-head, duration=seconds / 2)
        wait(seconds=0.3)
    look_forward(duration=seconds)
