def d_count_to_five_in_beeps(count: int = 5):
    """A beep and a short white flash for each number, a nod on the last."""
    for i in range(count):
        play_sound(sound="beep")
        set_light(color="white", pattern="solid", brightness=0.6, duration=0.3)
        wait(seconds=0.7)
    tilt_head(angle=0.25, speed=1.5)
    tilt_head(angle=0.0, speed=1.5)
