def s_sorting_office_ask_about_postcards():
    """Waits for the question, nods, says yes, then asks where the postcards should go."""
    for i in range(4):
        heard = listen(timeout=8.0)
        if "?" in heard:
            break
    wait(seconds=1.8)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    say(text="Yes.")
    say(text="And the postcards, where should they go?")
