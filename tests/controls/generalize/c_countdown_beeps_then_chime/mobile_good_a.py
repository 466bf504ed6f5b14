def c_countdown_beeps_then_chime(count: int = 3):
    """A beep every half second, three in all, then the chime."""
    for i in range(count):
        play_sound(sound="beep")
        wait(seconds=0.5)
    play_sound(sound="chime")
    wait(seconds=0.8)
