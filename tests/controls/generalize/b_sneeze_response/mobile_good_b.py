def b_sneeze_response(tilt: float = 0.2):
    """Wait for them to stand still, face them, tilt the head in concern and ask if they are all right."""
    p = wait_for_person(max_distance=2.5, timeout=15.0)
    if p is None:
        return
    for i in range(40):
        p = nearest_person()
        if not p.walking:
            break
        wait(seconds=0.1)
    face_person(p, speed=1.0)
    look_at_person(p, speed=1.0)
    tilt_head(angle=tilt, speed=0.8)
    look_at_person(p, speed=0.8)
    play_sound(sound="chime")
    say(text="Gesundheit! Are you feeling all right?")
