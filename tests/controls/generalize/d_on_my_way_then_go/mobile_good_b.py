def d_on_my_way_then_go():
    """Look at the caller, reply with a chime and the words, then turn and drive up to 1.2 m."""
    heard = listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    play_sound(sound="chime")
    say(text="On my way!")
    face_person(person=p, speed=1.0)
    look_forward(speed=1.5)
    move_forward(distance=p.distance - 1.2, speed=0.4)
