def greet_hello(color: str = "green"):
    """Greet hello: a friendly wordless greeting: turn to the person, cheerful chime, warm light and a paw wave.

    color: colour
    """
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    set_leds(color=color, brightness=0.8, duration=2.5)
    play_sound(sound="chime")
    set_body_pose(height=0.05, pitch=-0.1, speed_scale=0.8)
    wave_front_leg(leg="right", times=2)
    stand(speed_scale=0.6)
