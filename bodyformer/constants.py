"""Facts shared by every layer: frame rate, feature layout, speaking modes."""

FPS = 20  # motion and speech-feature frames per second (paper, sec. 3.1)
AUDIO_RATE = 16_000  # the default model's audio rate; hop = AUDIO_RATE // FPS = 800 samples
N_MELS = 27
WORD_DIM = 32  # word vectors after PCA
SPEECH_DIM = N_MELS + WORD_DIM  # 59: columns 0:27 log-mel, 27:59 word vectors

MODE_NS, MODE_SS, MODE_LS = 0, 1, 2  # not-speaking, short-speaking, long-speaking (appendix A)
MODE_NAMES = ("NS", "SS", "LS")
LONG_SPEAKING_SECONDS = 2.0  # an utterance longer than this is long-speaking

# what a model hears of the log-mel (speech.front_end), as its manifest names it
FRONT_ENDS = ("log-mel", "level-normalised")
DEFAULT_FRONT_END = "log-mel"  # models exported before the front-end existed
