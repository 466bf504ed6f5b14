def b_thanked_for_bags():
    """Beep and wave straight away (wrong: before the person has even arrived), then turn away."""
    play_sound(sound="happy")
    wave_front_leg(leg="right", times=2)
    rotate(angle=3.14, speed=1.0)
