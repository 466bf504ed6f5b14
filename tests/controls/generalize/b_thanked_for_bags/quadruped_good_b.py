def b_thanked_for_bags(color: str = "pink", waves: int = 2):
    """Wait for the person to stand still in front, then glow and give a little wave of a front leg."""
    p = wait_for_person(max_distance=2.5, timeout=15.0)
    if p is None:
        return
    for i in range(40):
        p = nearest_person()
        if not p.walking:
            break
        wait(seconds=0.1)
    set_leds(color=color, pattern="solid", brightness=0.8, duration=3.0)
    wave_front_leg(leg="left", times=waves)
    play_sound(sound="chime")
