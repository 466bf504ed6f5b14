def b_beep_five_one_second(times: int = 5, silence: float = 1.0):
    """Five beeps with a full second of silence after each one (0.3 s beep + 1 s), the light ticking along."""
    for i in range(times):
        play_sound(sound="beep")
        set_light(color="white", pattern="solid", brightness=0.4, duration=0.3)
        wait(seconds=0.3 + silence)
