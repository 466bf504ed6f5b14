def q_seem_tired_sad_sound_exactly_twice():
    """Sighs twice with a dim light but stands tall throughout (wrong: nothing in its body looks tired)."""
    set_leds(color="blue", brightness=0.2)
    play_sound(sound="sad")
    wait(seconds=1.5)
    play_sound(sound="sad")
    wait(seconds=1.5)
