def c_thank_after_their_story():
    """Thank them early with a happy sound and a paw wave (wrong: before they have finished)."""
    wait(seconds=3.0)
    play_sound(sound="happy")
    wave_front_leg(leg="right", times=2)
